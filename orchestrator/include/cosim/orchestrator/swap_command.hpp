#pragma once
// `cosim swap RUN --role ROLE --to NAME [--at-step K | --at-time T] [--strict]`: asks a running
// orchestrator, over DDS, to make NAME the active instance of ROLE, and waits for its answer.
#include <cstdint>
#include <string>

namespace cosim {

struct SwapCommand {
  std::string run;  // a run directory (with run.json) or a run id
  std::string role = "controller";
  std::string to;
  long long at_step = -1;
  std::string at_time;  // a duration such as 1s; empty = not given
  bool strict = false;
  std::uint32_t domain = 0;  // used when `run` is a run id
  std::string dds = "cyclone";
  int timeout_s = 30;
  // DDS-Security: the run's `cosim pki` directory, identity cosim_swap (default: the run's own,
  // from RUN_DIR/run.json).
  std::string security_dir;
};

// Prints the outcome; returns 0 when the swap was applied, 1 when refused (by the orchestrator,
// or because more than one listens on the run's partition), 2 for bad input (a run id that is
// not one, e.g. a pattern), 3 when no orchestrator answered.
int run_swap_command(const SwapCommand& cmd);

}  // namespace cosim
