#pragma once
// One co-simulation run, from a validated scenario to a run directory: launch (or wait for)
// the participants, drive lock-step time, shut down, compute metrics, write manifest.json and
// print a summary. Used by `cosim run` (launch = true) and `cosim orchestrate` (launch = false).
#include <optional>
#include <string>
#include <vector>

#include "cosim/core/protocol_topics.hpp"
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
  int window = 0;      // --window: steps granted at once; 0 = automatic (lookahead_window)
  bool plot = false;   // --plot: RUN_DIR/plot.png of the plant's state (plot_command.hpp)
  // --inproc: every participant a thread of this process over the in-process transport (no
  // DDS); overrides `dds` and the participants' own `dds:`. Only with launch.
  bool inproc = false;
  // --security DIR: DDS-Security with the identities of `cosim pki init DIR` (overrides the
  // scenario's `security: {dir}`).
  std::string security_dir;
  // --sched: how launched participants are scheduled; batch | normal force one, auto picks
  // (launch_scheduling).
  std::string sched = "auto";
};

// The Linux policy `cosim run` starts participant processes under: "batch" or "normal".
// auto: batch (no wake-up preemption: a producer runs on to its own wait instead of being
// preempted by the consumer it woke; +3-5 % on every vendor, docs/performance.md), except for
// paced runs (their wake-ups are deadlines) and runs with standbys (a sample then has two
// consumers, and the active one, woken first, would wait for its producer's second send: -4 %
// measured there).
inline std::string launch_scheduling(const RunRequest& rq, bool has_standbys) {
  if (rq.sched == "batch" || rq.sched == "normal") return rq.sched;
  return rq.pace > 0 || has_standbys ? "normal" : "batch";
}

// Steps granted at once (protocol::CoordinatorRules::window), 1..topics::kMaxWindow (the data
// topics' depth is sized for it). `requested` 0 picks kDefaultWindow; paced runs always get 1
// (a paced run releases one step at a time). Runs with standbys have windows too: a swap cuts
// the window before its step (StepCoordinator::slide_window).
inline constexpr int kDefaultWindow = topics::kMaxWindow;
inline int lookahead_window(int requested, bool paced) {
  if (paced) return 1;
  return requested > 0 ? requested : kDefaultWindow;
}

enum RunExit : int {
  kRunCompleted = 0,
  kRunAborted = 1,
  kRunBadInput = 2,
  kRunJoinFailed = 3,
  kRunDataLost = 5,  // a write to the run directory failed (disk full, ...): status `aborted`
  kRunInterrupted = 130,
};

int execute_run(const RunRequest& request);

// A secured run with processes on both vendors cannot join. Cyclone DDS 0.10 fails on every
// handshake request of Fast DDS 2.9 ("Begin handshake reply failed: Failed to convert octet
// sequence to ASN1 integer": Fast DDS 2.9.1 sends a DH+MODP-2048-256 public key Cyclone cannot
// decode, and has no setting to prefer ECDH). Choosing the certificate subjects, which set the
// GUIDs and so which side initiates, did not help: 8 subjects of a Cyclone participant against
// Fast DDS ones, 8 runs that never joined (docs/security.md). The reason,
// naming a participant of each vendor, when `vendors` (each participant's, and the
// orchestrator's last, "" when unknown) hold both; nullopt otherwise.
std::optional<std::string> secured_mixed_vendors(const Scenario& scenario,
                                                 const std::vector<std::string>& vendors);

}  // namespace cosim
