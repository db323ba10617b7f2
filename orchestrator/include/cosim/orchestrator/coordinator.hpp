#pragma once
// The orchestrator's side of lock-step time, over DDS. It publishes the RunConfig and roster,
// waits for every expected participant to be ready, grants step k+1 only when every active
// participant has reported step k done, and publishes the shutdown.
//
// The next grant is written from the DDS listener that receives the last done of a step (no
// thread hop on the critical path); the caller's thread only watches: progress, re-sending a
// grant that got no answer (the first grant after discovery can be lost), participant
// failures, and the caller's own abort conditions (a child process exited, Ctrl-C).
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "cosim/core/protocol_topics.hpp"
#include "cosim/transport/transport.hpp"

namespace cosim {

struct ExpectedParticipant {
  std::string name;
  std::string role;
  std::string service;
  bool needs_grant = true;   // see StepRole: grants after step 0 only to these
  bool reports_done = true;  // dones counted only from these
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

class Coordinator {
 public:
  Coordinator(Vendor vendor, const RunConfig& config, std::uint32_t domain,
              std::vector<ExpectedParticipant> expected);
  ~Coordinator();

  // Returns an error message (naming the participants) or nullopt once all are ready.
  // `abort_check` is called about every 50 ms; a non-empty result aborts the wait.
  std::optional<std::string> wait_ready(std::chrono::milliseconds timeout,
                                        const std::function<std::string()>& abort_check);

  DriveOutcome drive(const std::function<void(const DriveProgress&)>& on_progress,
                     const std::function<std::string()>& abort_check);

  void shutdown(RunStatus status, StepIndex last_step, const std::string& reason);
  // Waits until every participant announced finished/failed (or the timeout).
  bool wait_finished(std::chrono::milliseconds timeout);

  std::map<std::string, Announcement> announcements() const;
  std::vector<std::string> strays() const;  // names that announced but are not in the scenario
  std::vector<ParticipantEvent> events() const;  // reported by participants, in arrival order

 private:
  void on_done(const StepDone& d);
  // To every participant (step 0, re-sends) or only to those whose grant is not implied.
  void grant_locked(StepIndex k, bool to_all);

  RunConfig config_;
  std::vector<ExpectedParticipant> expected_;
  std::map<std::string, std::size_t> index_;
  std::unique_ptr<Transport> transport_;
  Writer<RunConfig> config_writer_;
  Writer<Roster> roster_writer_;
  std::vector<Writer<StepGrant>> grant_writers_;  // one per expected participant
  Writer<Shutdown> shutdown_writer_;
  Reader<Announcement> announce_reader_;
  Reader<StepDone> done_reader_;
  Reader<ParticipantEvent> event_reader_;

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::map<std::string, Announcement> announcements_;
  std::vector<std::string> strays_;
  std::vector<ParticipantEvent> events_;
  bool driving_ = false;
  StepIndex current_ = -1;
  std::vector<char> done_flags_;
  std::size_t done_count_ = 0;
  std::size_t reporters_ = 0;  // participants that report done
  StepIndex completed_ = 0;
  bool finished_ = false;
  std::string failure_;
  std::string failed_participant_;
  std::chrono::steady_clock::time_point t_first_grant_;
  std::chrono::steady_clock::time_point t_last_done_;
};

}  // namespace cosim
