#pragma once
// The orchestrator's side of lock-step time as a pure state machine: no DDS, no threads, no
// clock (cf. HELICS's TimeCoordinator). It takes events — an announcement, a done, a swap
// request, a participant lost, a tick of time passed in by the caller — and answers with
// actions (coordinator_actions.hpp) that its adapter sends (orchestrator/src/coordinator.cpp,
// over a Transport). Every rule of the run lives here and is unit-tested without processes
// (tests/protocol/step_coordinator_test.cpp):
//
// Lock step. Step k+1 is granted only when every present participant that reports dones has
// reported step k done — or, with a window of W steps (CoordinatorRules::window), step k+W,
// cut back to a step where participants report a done (window_end, protocol/window.hpp), and
// to the step before a pending swap.
// Grants after step 0 go only to participants whose grant is not implied (StepRole); step 0,
// re-sends and steps whose roster changed go to everyone present.
//
// Roster. A role may have one active instance and standbys. The roster is versioned; every
// grant names the version its step runs under. A swap (scheduled, or requested by `cosim swap`)
// takes effect at a step boundary: the roster is bumped before the step's grant, and the
// incoming instance's grant carries the outgoing one's last state (same service only).
//
// Faults. A lost participant is handled by its policy: `failover` promotes a present standby of
// its role and grants the unfinished step again, `pause` waits (up to pause_timeout) for a
// replacement announcing itself under the same name, `abort` ends the run. A standby lost is an
// event. A step not completed within step_deadline blames the root of the stall: a participant
// whose process is stopped, else a missing reporter none of whose sources is missing too.
//
// Admission. A name is held by the process that announced it first, or by the process launched
// under it; another process announcing the same name is refused while the participant is
// present. A replacement after a loss takes the name over.
#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cosim/protocol/coordinator_actions.hpp"
#include "cosim/types/protocol_types.hpp"

namespace cosim {

struct ExpectedParticipant {
  std::string name;
  std::string role;
  std::string service;
  bool needs_grant = true;   // see StepRole: grants after step 0 only to these
  bool reports_done = true;  // dones counted only from these
  bool standby = false;
  bool shadow = true;
  bool exit_after_swap = false;
  std::string fault_policy = "abort";  // failover | abort | pause
  std::vector<std::string> sources;    // whose outputs it reads (for the step-deadline message)
};

struct ScheduledSwapRequest {
  StepIndex at_step = 0;
  std::string role;
  std::string to;
  bool strict = false;
};

namespace protocol {

using Time = std::chrono::steady_clock::time_point;

struct CoordinatorRules {
  std::string run_id;
  SimTimeNs step_ns = 0;
  StepIndex steps = 0;
  std::chrono::milliseconds step_deadline{10000};  // a step not done by then is a fault
  std::chrono::milliseconds pause_timeout{60000};  // `pause`: wait this long for a replacement
  // No step completed for this long: the current grant is sent again (the first grant after
  // discovery can be lost; participants ignore duplicates).
  std::chrono::milliseconds regrant_after{500};
  std::vector<ScheduledSwapRequest> swaps;  // from the scenario
  // Paced runs: a completed step's successor is held until release_next() (the adapter knows
  // the release times; see step_pacer.hpp).
  bool paced = false;
  std::string this_host;  // the orchestrator's host: where launched processes run
  // Lookahead: steps granted at once, from the first step not yet done by everyone. 1 is strict
  // lock step (a grant per step, after the last done of the one before). With more, grants
  // slide ahead of the dones, participants proceed on their data dependencies inside the
  // window, and the done -> grant round trip leaves the step's critical path. Nothing changes
  // inside a window: a swap cuts the window before it and lands once every step before it is
  // done (slide_window); a failover lands at the first step not done by everyone, and
  // consumers already past it keep what they computed. A paced run is always 1 (it releases
  // one step at a time).
  StepIndex window = 1;
};

// Whether participant i's process is not running now (stopped, a zombie, gone): a short
// description of its state, or nullopt (running, or not a process the caller can look at).
using ProcessCheck = std::function<std::optional<std::string>(std::size_t)>;

class StepCoordinator {
 public:
  StepCoordinator(std::vector<ExpectedParticipant> expected, CoordinatorRules rules);

  const std::vector<ExpectedParticipant>& expected() const { return expected_; }
  std::optional<std::size_t> index_of(const std::string& name) const;
  // Participant i was launched as process `pid` on this host (admission: the name is its).
  void set_launched(std::size_t i, int pid);
  int launched_pid(std::size_t i) const { return launched_pid_[i]; }

  // An announcement on the run's partition. Returns true when it comes from an admitted process
  // of the roster (a sign of life); strays and refused intruders return false.
  bool on_announcement(const Announcement& a, CoordinatorActions& out);
  // A done. Returns true when it comes from a present participant (a sign of life).
  bool on_done(const StepDone& d, CoordinatorActions& out);
  void on_swap_request(const SwapRequest& r, CoordinatorActions& out);
  // Participant i is gone (process exit, confirmed lapse, probe, deadline): applies its fault
  // policy. Returns the reason the run aborts, or "" when it goes on (failover, pause, a
  // standby, an instance already swapped out or lost). The first cause of a failure wins.
  std::string on_lost(std::size_t i, const std::string& reason, Time now, CoordinatorActions& out);
  // The run fails for a reason outside the protocol (a participant announced failed, Ctrl-C,
  // a child process exited): ignored when a failure is already known or the run is finished.
  void fail(const std::string& why, const std::string& participant = "");
  // An event of the adapter's for the run's record (liveliness lapses).
  void record(nlohmann::json event) { run_events_.push_back(std::move(event)); }

  // Driving. start(): step 0 granted to everyone. tick(): re-sends, the pause timeout and the
  // step deadline, at the time `now` the caller read. release_next(): the held grant (paced).
  // end(): the drive is over; swaps still pending are refused.
  void start(Time now, CoordinatorActions& out);
  void tick(Time now, const ProcessCheck& stopped, CoordinatorActions& out);
  void release_next(CoordinatorActions& out);
  void end(CoordinatorActions& out);
  // Draining. A run that fails because a participant failed at step f (a failed done) still
  // completes steps up to f - 1 where a window let the dones lag behind: the adapter tells
  // everyone to finish them (Shutdown, status draining, last_step = drain_to()), waits until
  // drained() (or a timeout), then end_drain() counts what the dones say was completed. So an
  // aborted run's `steps` and recording are those of strict lock step, for every window.
  std::optional<StepIndex> drain_to() const;  // nullopt: nothing to drain
  bool drained() const;  // every present reporter that has not failed reported drain_to()
  void end_drain();

  bool driving() const { return driving_; }
  bool finished() const { return finished_; }
  bool grant_pending() const { return grant_pending_; }
  StepIndex current() const { return current_; }
  StepIndex completed() const { return completed_; }
  const std::string& failure() const { return failure_; }
  const std::string& failed_participant() const { return failed_participant_; }
  const std::string& paused_for() const { return paused_for_; }
  const Roster& roster() const { return roster_; }
  bool present(std::size_t i) const { return roster_.entries[i].present; }
  const std::map<std::string, Announcement>& announcements() const { return announcements_; }
  const Announcement* announcement_of(std::size_t i) const;
  const std::vector<std::string>& strays() const { return strays_; }
  const std::vector<nlohmann::json>& run_events() const { return run_events_; }
  // Names of the expected participants not announced ready, each with "(never joined)" or
  // "(joined, not ready)".
  std::vector<std::string> not_ready() const;
  // Every present participant has announced finished or failed.
  bool all_finished() const;
  std::string describe(std::size_t i) const;  // "'plant' (pid 12, host h)"

 private:
  struct Handover {
    StepIndex step = -1;
    std::string from;
    std::string blob;
  };
  struct PendingSwap {
    StepIndex at_step = 0;
    std::string role, to;
    bool strict = false;
    std::string mode;  // scheduled | requested
    std::string request_id;
    bool answered = false;  // a request for a later step, answered "scheduled" when it came
  };

  void grant(StepIndex k, bool to_all, CoordinatorActions& out) const;
  void publish_roster(StepIndex effective_step, CoordinatorActions& out);
  void maybe_advance(CoordinatorActions& out);
  void grant_next(CoordinatorActions& out);  // paced: current_ + 1, then slide_window
  // After a loss changed the roster at step k = current_: k and the window's end granted
  // again to everyone, under the new version.
  void regrant_under_new_roster(StepIndex k, CoordinatorActions& out);
  // Grants up to window_end(current_) (swaps of the first newly granted step applied first).
  void slide_window(CoordinatorActions& out);
  std::string lost(std::size_t i, const std::string& reason, Time now, CoordinatorActions& out);
  void fail_for(std::size_t i, const std::string& abort);
  // A participant's own report of failure (a failed done or announcement): kept even after the
  // last step, so that a recorder failing while it flushes is not taken for a clean run.
  void note_failure(const std::string& why, const std::string& participant);
  std::string check_swap(const PendingSwap& s) const;  // "" when it can be applied now
  void apply_swaps(StepIndex k, CoordinatorActions& out);
  void reply(const PendingSwap& s, bool accepted, StepIndex step, const std::string& why,
             CoordinatorActions& out) const;
  std::optional<std::size_t> active_of(const std::string& role) const;
  // Makes `to` the active instance of its role from step k (roster bumped) and queues the
  // outgoing instance's last state for `to`'s grant of k; returns that blob ("" if none).
  std::string hand_over(std::size_t from, std::size_t to, StepIndex k, CoordinatorActions& out);
  bool awaited(std::size_t i) const;  // a present reporter whose done is still missing
  // Appends who has not reported the current step to `report`; returns the one to blame.
  std::optional<std::size_t> stall_root(std::string& report) const;
  bool admit(std::size_t i, const Announcement& a, CoordinatorActions& out);

  std::vector<ExpectedParticipant> expected_;
  CoordinatorRules rules_;
  std::map<std::string, std::size_t> index_;
  std::vector<int> launched_pid_;  // 0: not launched by us
  std::map<std::string, Announcement> announcements_;
  std::vector<std::string> strays_;
  std::map<std::string, bool> answered_;  // "name pid host" -> admitted
  std::vector<nlohmann::json> run_events_;
  Roster roster_;                      // current version; entries in expected_ order
  std::vector<std::string> state_;     // last state blob (hex) reported in a done, per participant
  std::vector<StepIndex> state_step_;  // the step of that done
  std::vector<Handover> handover_;     // what the next grant to a participant hands over
  std::vector<PendingSwap> swaps_;
  std::vector<StepIndex> last_done_;  // per participant: the last step it reported done
  bool driving_ = false;
  bool finished_ = false;
  bool grant_pending_ = false;
  StepIndex current_ = -1;      // the first step not done by every reporter
  StepIndex granted_end_ = -1;  // the last step granted
  StepIndex completed_ = 0;
  std::string failure_;
  std::string failed_participant_;
  // The step of the failed done that is the run's failure, and every failed participant's.
  std::optional<StepIndex> failed_step_;
  std::map<std::size_t, StepIndex> failed_at_;
  std::string paused_for_;  // `pause`: waiting for a replacement of it since pause_since_
  Time pause_since_{};
  // tick(): the last completed count seen, when it last changed, the last re-send.
  StepIndex last_seen_ = -1;
  Time last_change_{};
  Time last_regrant_{};
};

}  // namespace protocol
}  // namespace cosim
