#pragma once
// The orchestrator's side of lock-step time, over a Transport: the DDS adapter of the protocol
// core (cosim/protocol/step_coordinator.hpp), where every rule of the run lives — lock step,
// roster and swaps, fault policies, the step deadline, admission. This class owns what the core
// must not: the DDS readers and writers, the threads and the clock, and the evidence of who is
// alive (cosim/core/liveness.hpp: a lapse of a process on this host is checked against /proc; a
// lapse of one on another host is confirmed by silence over several leases; local processes are
// probed every quarter lease, so a frozen one is named within about a lease on both vendors).
//
// The next grant is written from the DDS listener that receives the last done of a step (no
// thread hop on the critical path); the caller's thread only watches: progress, the core's
// tick (re-sends, pause timeout, step deadline), liveness, and the caller's own abort conditions
// (a child process exited, Ctrl-C).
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
#include "cosim/protocol/step_coordinator.hpp"
#include "cosim/transport/transport.hpp"

namespace cosim {

struct CoordinatorOptions {
  // How long to listen for another orchestrator of the same run id before publishing anything
  // (0: no check, for generated ids that cannot collide). See README, "The run directory".
  std::chrono::milliseconds run_id_check{0};
  std::chrono::milliseconds lease{1000};           // participants' liveliness lease
  std::chrono::milliseconds step_deadline{10000};  // a step not done by then is a fault
  std::chrono::milliseconds pause_timeout{60000};  // `pause`: wait this long for a replacement
  std::vector<ScheduledSwapRequest> swaps;         // from the scenario
  double pace = 0;         // > 0: release step k no earlier than k h / pace after the first grant
  int window = 1;          // steps granted at once (protocol::CoordinatorRules::window)
  SecurityFiles security;  // DDS-Security: the orchestrator's identity (off when empty)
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

  // Waits until every participant in `names` has announced itself (whatever its state), at
  // most `timeout`; returns whether all did.
  bool wait_announced(const std::vector<std::string>& names, std::chrono::milliseconds timeout);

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
  void refuse_if_run_id_in_use(std::chrono::milliseconds listen);
  void on_done(const StepDone& d);
  void on_announcement(const Announcement& a);
  void on_swap_request(const SwapRequest& r);
  // Writes what the core asked for (out_), times a completed step and releases a paced one.
  void send_locked();
  // The state of participant i's process when it runs on this host and its pid is known.
  std::optional<ProcessProbe> probe_locked(std::size_t i) const;
  // Runs the liveness judge: events for lapses of live processes, losses for the rest.
  void judge_locked(std::chrono::steady_clock::time_point now);

  RunConfig config_;
  CoordinatorOptions options_;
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
  protocol::StepCoordinator core_;
  protocol::CoordinatorActions out_;  // the core's answer to the event being handled
  std::vector<ParticipantEvent> events_;
  std::vector<char> ever_alive_;  // liveliness seen at least once
  LivenessJudge judge_;
  std::vector<char> remote_;            // placed on another host: never probed
  std::vector<int> liveliness_events_;  // per participant, to bound the manifest
  std::chrono::steady_clock::time_point t_first_grant_;
  std::chrono::steady_clock::time_point t_last_done_;
  // The paced mode (`--pace`): the next step's grant waits for its release time.
  std::optional<StepPacer> pacer_;
};

}  // namespace cosim
