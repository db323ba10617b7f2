#pragma once
// Runs participants as threads of this process (`cosim run --inproc`): each thread is what a
// service executable is after its command line, run_service() with the in-process transport,
// so its exit code (and the error line behind it) ends the participant as a process's exit
// would. The orchestrator's process is theirs: no _Exit, no PR_SET_PDEATHSIG, and the signal
// flag they watch is this process's (Ctrl-C stops the run and every participant).
//
// A thread cannot be killed: stop_all() waits for the participants to end (they do once the
// orchestrator publishes the shutdown), then raises the signal flag (what SIGTERM does to a
// process), and one that has still not ended after the second grace is left running with a
// message (it ends with the process). Their messages go to this process's stderr: there is no
// per-participant log in RUN_DIR/logs in-process.
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "cosim/core/participant_runtime.hpp"
#include "cosim/core/service_entry.hpp"
#include "cosim/orchestrator/participant_launcher.hpp"

namespace cosim {

class InprocLauncher final : public ParticipantLauncher {
 public:
  InprocLauncher() = default;
  ~InprocLauncher() override;  // waits for every thread (stop_all() first bounds the wait)
  InprocLauncher(const InprocLauncher&) = delete;
  InprocLauncher& operator=(const InprocLauncher&) = delete;

  // Starts participant `options.name` of `service` on a thread of its own.
  void start(const ServiceEntry& service, const ParticipantOptions& options);

  std::vector<ChildProcess> poll() override;
  void stop_all(std::chrono::milliseconds grace) override;
  // A thread cannot be fenced: a participant declared lost is out of the roster, and what it
  // may still publish is ignored by everyone (the roster, not the transport, decides).
  void kill_child(const std::string&) override {}
  std::vector<ChildProcess> snapshot() const override;
  std::string what_it_is() const override { return "its thread"; }
  std::string last_words(const ChildProcess& c) const override;
  std::vector<std::string> write_errors() const override { return {}; }

 private:
  struct Participant {
    ChildProcess state;
    std::string message;  // the error line run_service printed, if any
    bool reported = false;
    std::thread thread;
  };
  // Shared with the threads, so that one left running never touches a destroyed launcher.
  struct Board {
    std::mutex mu;
    std::condition_variable ended;
  };

  std::shared_ptr<Board> board_ = std::make_shared<Board>();
  std::vector<std::shared_ptr<Participant>> participants_;  // under board_->mu
};

}  // namespace cosim
