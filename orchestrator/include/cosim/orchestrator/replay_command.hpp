#pragma once
// `cosim replay RUN_DIR --replace ROLE=SERVICE|FRAGMENT [--out DIR]`: runs one participant live
// against the recorded outputs of every other participant of a run, in lock step, and reports
// the first step where its outputs depart from the recorded ones (a table per field and a plot).
//
// How: a generated scenario (DIR/replay.yaml) keeps the recorded run's clock, seed and wiring;
// the role's active instance runs as SERVICE (or the recorded participant with FRAGMENT's keys
// over its own), every other participant becomes a `replay_source` publishing its recorded
// CSV rows, one row per step, and a recorder records everything into DIR, which is a run
// directory of its own. Open loop by construction: the recorded outputs do not react to the
// replayed participant.
#include <string>

namespace cosim {

struct ReplayRequest {
  std::string run_dir;
  std::string replace;  // ROLE=SERVICE or ROLE={YAML mapping}
  std::string out_dir;  // empty: RUN_DIR-replay-ROLE
  std::string dds;      // empty: the recorded run's
};

// Prints the report; 0 when the replay ran (departure or not), 1 when the replay run failed,
// 2 for bad input (no such run, unknown role, a signal the replayed participant reads that the
// recording does not hold).
int run_replay_command(const ReplayRequest& request);

}  // namespace cosim
