#pragma once
// A running co-simulation as another process reaches it (`cosim swap`, `cosim inspect`,
// `cosim echo`): from its run directory (run.json, the scenario it runs, its hosts' DDS files)
// or from a bare run id, with the domain and vendor given on the command line.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "cosim/core/scenario.hpp"
#include "cosim/sim_time.hpp"
#include "cosim/transport/transport.hpp"

namespace cosim {

// Why a run cannot be reached (one line, for `error: ...`); the commands exit 2 on it.
class LiveRunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LiveRun {
  std::string run_id;
  std::string run_dir;  // "" when given by run id
  std::uint32_t domain = 0;
  Vendor vendor = Vendor::cyclone;
  SimTimeNs step_ns = 0;        // 0 when unknown (a run id only)
  std::string security_dir;     // the run's `cosim pki` directory ("" = unsecured)
  std::string dds_config_file;  // a run on several hosts: this host's DDS file ("" = default)
};

// `run` is a run directory or a run id (then `domain` and `dds` say where it is); a directory's
// run.json gives them instead, and its security directory unless `security_dir` is given.
// Throws LiveRunError: no run.json, a run id that is not one (a pattern would reach other runs),
// an in-process run (no other process can reach it; `what_instead` says what to do then).
LiveRun find_live_run(const std::string& run, std::uint32_t domain, const std::string& dds,
                      const std::string& security_dir, const std::string& what_instead);

// The transport options that reach it; `identity` is the one used on a secured run
// (identities/IDENTITY of its security directory). Throws LiveRunError if a file is missing.
TransportOptions live_run_transport_options(const LiveRun& run, const std::string& identity);

// The run's configuration as its orchestrator publishes it (transient-local, so a late reader
// gets it), and the scenario parsed from it as the participants parse it; nullopt when none
// arrives within `timeout` (no orchestrator of that run on that domain and vendor).
struct LiveRunConfig {
  RunConfig config;
  Scenario scenario;
};
std::optional<LiveRunConfig> wait_for_run_config(Transport& transport, const std::string& run_id,
                                                 std::chrono::milliseconds timeout);

// What the read-only tools (`cosim inspect`, `cosim echo`) are told of a run on the command line.
struct LiveRunArgs {
  std::string run;           // a run directory (with run.json) or a run id
  std::uint32_t domain = 0;  // when `run` is a run id
  std::string dds = "cyclone";
  int timeout_s = 10;  // to find the run (its configuration)
};

// A read-only tool listening to a run: a transport on its partition, and its configuration.
struct LiveRunListener {
  LiveRun run;
  std::unique_ptr<Transport> transport;
  LiveRunConfig found;
};
// Refuses a secured run (no identity may read every topic: `what` cannot be done) and an
// in-process one, then waits for the run's configuration. On failure prints one line and sets
// `exit_code` (2: bad input, 3: no run answered).
std::optional<LiveRunListener> listen_to_live_run(const LiveRunArgs& target,
                                                  const std::string& what, int& exit_code);

}  // namespace cosim
