#pragma once
// Looking into a live run, read-only, over DDS (what `ros2 topic list / hz / echo` give):
//
//   cosim inspect RUN          participants (role, active/standby, state, host, vendor, pid),
//                              signals with their types and sample rates, the current step and
//                              steps/s, watched for a while;
//   cosim echo RUN SIGNAL      the samples of one signal as they are published, as the rows the
//                              recorder writes (step,t,fields).
//
// Both only subscribe: they publish nothing on the run's partition, so the lock step does not
// wait on them (an extra reader of a KEEP_LAST topic never blocks its writer) and the
// orchestrator does not see them. RUN is a run directory or a run id, as for `cosim swap`.
#include <string>

#include "cosim/orchestrator/live_run.hpp"

namespace cosim {

struct InspectCommand {
  LiveRunArgs target;
  std::string watch = "1s";  // how long rates and steps/s are measured over
};

struct EchoCommand {
  LiveRunArgs target;
  std::string signal;      // PARTICIPANT.PORT
  long long count = -1;    // stop after this many samples (-1: until the run ends)
  std::string duration;    // stop after this long ("" = until the run ends)
  bool no_header = false;  // rows only
};

// 0 when done, 2 for bad input (not a run, unknown signal), 3 when no run answered.
int run_inspect_command(const InspectCommand& cmd);
int run_echo_command(const EchoCommand& cmd);

}  // namespace cosim
