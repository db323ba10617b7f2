#pragma once
// The orchestrator's side of lock-step time, over DDS. It publishes the RunConfig and roster,
// waits for every expected participant to be ready, grants step k+1 only when every present
// participant that reports dones has reported step k done, and publishes the shutdown.
//
// The next grant is written from the DDS listener that receives the last done of a step (no
// thread hop on the critical path); the caller's thread only watches: progress, re-sending a
// grant that got no answer (the first grant after discovery can be lost), the step deadline,
// participant failures, and the caller's own abort conditions (a child process exited, Ctrl-C).
//
// Roster. A role may have one active instance and standbys. The roster is versioned; every
// grant names the version its step runs under, and a participant runs a step only once it has
// that roster, so "who is active at step k" is decided by the orchestrator alone and seen alike
// by everyone, whatever the timing. A swap (scheduled in the scenario or asked for by
// `cosim swap`) takes effect at a step boundary: the roster is bumped before the step's grant.
// Who is lost is decided by evidence, not by DDS liveliness alone (cosim/core/liveness.hpp): a
// lapse of a process on this host is checked against /proc (running: an event; gone or frozen:
// lost); a lapse of one on another host is confirmed by silence over a window of several leases.
// Local processes are probed every quarter lease during the run, so a frozen one (SIGSTOP) is
// named within about a lease on both vendors, whether or not DDS reports a lapse.
//
// A lost participant (process exit, probe, confirmed lapse, step deadline) is handled by its
// policy: `failover` promotes a standby and re-grants the unfinished step, `pause` waits for a
// replacement under the same name, `abort` ends the run.
//
// Why not DDS exclusive ownership: it picks the writer by strength per sample as samples
// arrive, so a change of owner lands at a point in wall time, not at a step boundary, and the
// standby's shadow samples could not be recorded from the same topic. A roster version in the
// grant makes the switch a property of simulated time, identical on every vendor and placement.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/core/liveness.hpp"
#include "cosim/core/protocol_topics.hpp"
#include "cosim/orchestrator/step_pacer.hpp"
#include "cosim/transport/transport.hpp"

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

struct CoordinatorOptions {
  // How long to listen for another orchestrator of the same run id before publishing anything
  // (0: no check, for generated ids that cannot collide). See README, "The run directory".
  std::chrono::milliseconds run_id_check{0};
  std::chrono::milliseconds lease{1000};           // participants' liveliness lease
  std::chrono::milliseconds step_deadline{10000};  // a step not done by then is a fault
  std::chrono::milliseconds pause_timeout{60000};  // `pause`: wait this long for a replacement
  std::vector<ScheduledSwapRequest> swaps;         // from the scenario
  double pace = 0;  // > 0: release step k no earlier than k h / pace after the first grant
};

struct DriveProgress {
  StepIndex completed = 0;  // steps every participant has reported done
  StepIndex total = 0;
  double wall_s = 0.0;
};

struct DriveOutcome {
  bool completed = false;
  StepIndex steps_done = 0;  // number of fully completed steps
  double wall_s = 0.0;       // from the first grant to the last done
  std::string failure;       // who and why, when not completed
  std::string failed_participant;
};

// Another orchestrator is live on the run id's partition: what() names it (pid, host).
class RunIdInUse : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Coordinator {
 public:
  // Throws RunIdInUse (before publishing anything) when options.run_id_check finds another
  // orchestrator of config.run_id.
  Coordinator(Vendor vendor, const RunConfig& config, std::uint32_t domain,
              std::vector<ExpectedParticipant> expected, CoordinatorOptions options = {});
  ~Coordinator();

  // Returns an error message (naming the participants) or nullopt once all are ready.
  // `abort_check` is called about every 50 ms; a non-empty result aborts the wait.
  std::optional<std::string> wait_ready(std::chrono::milliseconds timeout,
                                        const std::function<std::string()>& abort_check);

  DriveOutcome drive(const std::function<void(const DriveProgress&)>& on_progress,
                     const std::function<std::string()>& abort_check);

  // `name` was launched as process `pid` on this host: its exits are the launcher's to report
  // (with the exit code), and another process announcing itself under `name` is refused even
  // if it comes first.
  void set_launched(const std::string& name, int pid);
  // `name` runs on another host of the scenario (`host:`, issue 13), even if its process is
  // visible here (a namespace host of the test bed shares our pids): it is judged as remote —
  // by silence over the confirmation window, never by a probe of a process that may be alive
  // but cut off from the run's network.
  void set_remote(const std::string& name);
  // With `pace`: {"factor", "deadline_misses", "worst_lateness_s", "worst_step"}; else null.
  nlohmann::json pace_report() const;

  // A participant is gone (its process exited, its liveliness lapsed, it missed the deadline).
  // Applies its fault policy; returns the reason to abort the run, or "" when the run goes on
  // (failover, pause, a standby lost, an instance that was swapped out and left).
  std::string participant_lost(const std::string& name, const std::string& reason);

  void shutdown(RunStatus status, StepIndex last_step, const std::string& reason);
  // Waits until every present participant announced finished/failed (or the timeout).
  bool wait_finished(std::chrono::milliseconds timeout);

  std::map<std::string, Announcement> announcements() const;
  std::vector<std::string> strays() const;       // names that announced but are not in the scenario
  std::vector<ParticipantEvent> events() const;  // reported by participants, in arrival order
  // The orchestrator's own events (swap, failover, standby_lost, paused, resumed, refused
  // swaps), each a JSON object with step, kind, participant, detail and kind-specific fields.
  std::vector<nlohmann::json> run_events() const;
  Roster roster() const;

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
  };

  void refuse_if_run_id_in_use(std::chrono::milliseconds listen);
  void on_done(const StepDone& d);
  void on_announcement(const Announcement& a);
  void on_swap_request(const SwapRequest& r);
  // To every present participant (step 0, re-sends, roster changes) or only to those whose
  // grant is not implied.
  void grant_locked(StepIndex k, bool to_all);
  void publish_roster_locked(StepIndex effective_step);
  void maybe_advance_locked();
  void grant_next_locked();  // current_ + 1: swaps applied, granted
  std::string lost_locked(std::size_t i, const std::string& reason);
  // Checks a swap against the roster now; "" when it can be applied.
  std::string check_swap_locked(const PendingSwap& s) const;
  void apply_swaps_locked(StepIndex k);
  void reply_locked(const PendingSwap& s, bool accepted, StepIndex step, const std::string& why);
  std::optional<std::size_t> active_of_locked(const std::string& role) const;
  // Makes `to` the active instance of its role from step k (roster bumped) and queues the
  // outgoing instance's last state for `to`'s grant of k; returns that blob ("" if none).
  std::string hand_over_locked(std::size_t from, std::size_t to, StepIndex k);
  bool awaited_locked(std::size_t i) const;  // a present reporter whose done is still missing
  // Appends who has not reported the current step to `report`; returns the one to blame.
  std::optional<std::size_t> stall_root_locked(std::string& report) const;
  std::string describe_locked(std::size_t i) const;  // "'plant' (pid 12, host h)"
  void event_locked(nlohmann::json e);
  // Answers a participant process's announcement (admitted or refused, see kAdmission); true
  // when it is admitted and its announcement may be used.
  bool admit_locked(std::size_t i, const Announcement& a);
  // The state of participant i's process when it runs on this host and its pid is known.
  std::optional<ProcessProbe> probe_locked(std::size_t i) const;
  // Runs the liveness judge: events for lapses of live processes, losses for the rest.
  void judge_locked(std::chrono::steady_clock::time_point now);
  // Sets failure_ (the first cause wins) for an abort returned by lost_locked.
  void fail_locked(std::size_t i, const std::string& abort);

  RunConfig config_;
  std::vector<ExpectedParticipant> expected_;
  CoordinatorOptions options_;
  std::map<std::string, std::size_t> index_;
  std::unique_ptr<Transport> transport_;
  Writer<Announcement> orchestrator_writer_;        // who drives this run id (see refuse_if_...)
  Writer<Announcement> orchestrator_alive_writer_;  // our liveliness, faults.lease
  Announcement self_;                               // what it carries: our pid and host
  Writer<Announcement> admission_writer_;
  Writer<RunConfig> config_writer_;
  Writer<Roster> roster_writer_;
  std::vector<Writer<StepGrant>> grant_writers_;  // one per expected participant
  Writer<Shutdown> shutdown_writer_;
  Writer<SwapReply> swap_reply_writer_;
  Reader<Announcement> announce_reader_;
  Reader<StepDone> done_reader_;
  Reader<ParticipantEvent> event_reader_;
  Reader<SwapRequest> swap_reader_;
  std::vector<Reader<Announcement>> alive_readers_;  // one per expected participant

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::map<std::string, Announcement> announcements_;
  std::vector<std::string> strays_;
  std::vector<ParticipantEvent> events_;
  std::vector<nlohmann::json> run_events_;
  Roster roster_;                   // current version; entries in expected_ order
  std::vector<std::string> state_;  // last state blob (hex) reported in a done, per participant
  std::vector<Handover> handover_;  // what the next grant to a participant hands over
  std::vector<char> ever_alive_;    // liveliness seen at least once
  LivenessJudge judge_;
  std::vector<int> launched_pid_;         // 0: not launched by us
  std::vector<char> remote_;              // placed on another host: never probed
  std::map<std::string, bool> answered_;  // "name pid host" -> admitted
  std::vector<int> liveliness_events_;    // per participant, to bound the manifest
  std::vector<PendingSwap> swaps_;
  bool driving_ = false;
  StepIndex current_ = -1;
  std::vector<char> done_flags_;
  StepIndex completed_ = 0;
  bool finished_ = false;
  std::string failure_;
  std::string failed_participant_;
  // `pause`: waiting for a replacement of paused_for_ since pause_since_.
  std::string paused_for_;
  std::chrono::steady_clock::time_point pause_since_;
  std::chrono::steady_clock::time_point t_first_grant_;
  // The paced mode (`--pace`): the next step's grant waits for its release time.
  std::optional<StepPacer> pacer_;
  bool grant_pending_ = false;
  std::chrono::steady_clock::time_point t_last_done_;
};

}  // namespace cosim
