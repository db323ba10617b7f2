#pragma once
// Where a run's processes go when its scenario has `hosts:` (issue 13): the orchestrator is on
// the host that owns one of this machine's addresses; every host gets its DDS files in the run
// directory (dds_host_config.hpp); a participant with `host: H` is started through H's `launch`
// prefix with H's DDS files in its environment, or is left to be started by hand when H has no
// `launch`. A scenario without `hosts:` is a one-host run and none of this applies.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cosim/core/scenario.hpp"
#include "cosim/orchestrator/dds_host_config.hpp"

namespace cosim {

class RunPlacement {
 public:
  // Writes the DDS files and points this process (and the children it starts on its own host)
  // at its host's: call it before any DDS entity exists. Throws std::invalid_argument when this
  // machine has none of the hosts' addresses, std::runtime_error when a file cannot be written.
  RunPlacement(const Scenario& sc, const std::string& run_dir);

  const std::string& local_host() const { return local_; }
  // The ProcessLauncher prefix for a participant: {} on the orchestrator's host, else the
  // host's launch words and `env` with its DDS files; nullopt when it is started by hand.
  std::optional<std::vector<std::string>> launch_prefix(const ParticipantSpec& p) const;
  // "host h3 (10.77.0.3)", for messages that name where a participant was to run.
  std::string where(const ParticipantSpec& p) const;
  // The DDS files a hand-started participant on its host should be given.
  const DdsHostFiles& files_of(const ParticipantSpec& p) const;

 private:
  const HostSpec& host_of(const ParticipantSpec& p) const;
  const Scenario& sc_;
  std::string local_;
  std::map<std::string, DdsHostFiles> files_;
};

}  // namespace cosim
