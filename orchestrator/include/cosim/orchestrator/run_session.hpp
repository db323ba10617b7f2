#pragma once
// One co-simulation run, from a validated scenario to a run directory: launch (or wait for)
// the participants, drive lock-step time, shut down, compute metrics, write manifest.json and
// print a summary. Used by `cosim run` (launch = true) and `cosim orchestrate` (launch = false).
#include <string>
#include <vector>

#include "cosim/core/scenario.hpp"

namespace cosim {

struct RunRequest {
  std::string scenario_path;
  std::vector<Override> overrides;
  std::string out_dir;          // empty: runs/<name>-<timestamp>
  std::string dds = "cyclone";  // fast | cyclone | mixed
  std::uint32_t domain = 0;
  std::string run_id;  // empty: generated
  bool launch = true;
  int join_timeout_s = 30;
  bool quiet = false;  // no progress lines
  double pace = 0;     // --pace: > 0 releases step k no earlier than k h / pace (1 = real time)
  // --inproc: every participant a thread of this process over the in-process transport (no
  // DDS); overrides `dds` and the participants' own `dds:`. Only with launch.
  bool inproc = false;
};

enum RunExit : int {
  kRunCompleted = 0,
  kRunAborted = 1,
  kRunBadInput = 2,
  kRunJoinFailed = 3,
  kRunDataLost = 5,  // a write to the run directory failed (disk full, ...): status `aborted`
  kRunInterrupted = 130,
};

int execute_run(const RunRequest& request);

}  // namespace cosim
