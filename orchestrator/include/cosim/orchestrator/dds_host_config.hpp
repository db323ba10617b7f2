#pragma once
// The DDS configuration of a run whose participants sit on several hosts (scenario `hosts:`,
// issue 13). Real networks often have no multicast, so discovery is by unicast: every process
// is given the addresses of all the run's hosts as its peers, and binds to its own host's
// address. Both vendors get the same ranges as the one-host files in deploy/dds (60 participant
// indices), which say why. The files are written into the run directory, one pair per host:
// RUN_DIR/dds/HOST/cyclonedds.xml and RUN_DIR/dds/HOST/fastdds_profiles.xml.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cosim/core/scenario.hpp"

namespace cosim {

// The XML texts for a process bound to `own_address`, with `peers` (every host's address).
std::string cyclone_host_config(const std::string& own_address,
                                const std::vector<std::string>& peers);
std::string fastdds_host_config(const std::string& own_address,
                                const std::vector<std::string>& peers);

struct DdsHostFiles {
  std::string cyclone, fastdds;  // absolute paths
  // The variables the transport and the vendors read (deploy/dds/README.md, "which file").
  std::vector<std::string> environment() const;
};

// How to start a process on host `h`: its `launch` split at blanks (no shell quoting: `ssh
// user@host`, `ip netns exec NS`), then `env` with the host's DDS files.
std::vector<std::string> launch_words(const HostSpec& h, const DdsHostFiles& f);

// Writes both files for every host of the scenario; returns them by host name. Throws
// std::runtime_error naming the file when one cannot be written.
std::map<std::string, DdsHostFiles> write_dds_host_configs(const Scenario& sc,
                                                           const std::string& run_dir);

// The host of `sc.hosts` whose address belongs to one of this machine's interfaces (where the
// orchestrator is); nullopt when none does.
std::optional<std::string> local_host_of(const Scenario& sc);

}  // namespace cosim
