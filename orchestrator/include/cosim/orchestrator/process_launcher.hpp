#pragma once
// Starts participant processes, watches them, and ends them; children get PR_SET_PDEATHSIG so
// none outlives a killed orchestrator.
//
// Each child's stdout and stderr go through a pipe that a thread of the launcher copies to the
// child's log file, so that every write of a log is checked here (a child writing its stderr
// into a full disk would lose lines without anyone knowing): write_errors() says which logs are
// incomplete. After a write fails the pipe is still drained, so the child never blocks on it.
// What a child writes after the orchestrator died is lost (it is being stopped by then).
#include <sys/types.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cosim/orchestrator/participant_launcher.hpp"

namespace cosim {

class ProcessLauncher final : public ParticipantLauncher {
 public:
  ProcessLauncher() = default;
  ~ProcessLauncher() override;  // terminates whatever is still running
  ProcessLauncher(const ProcessLauncher&) = delete;
  ProcessLauncher& operator=(const ProcessLauncher&) = delete;

  // Throws std::runtime_error if the executable does not exist, or fork or the log fails.
  // With a `prefix` (e.g. {"ip", "netns", "exec", "NS"} or {"ssh", "user@host"}, then
  // {"env", "VAR=VALUE", ...}) the child runs `prefix... executable args...`: the pid is the
  // prefix's process (the same as the participant's for ip netns exec and env, which exec).
  // `environment` ("VAR=VALUE") is set over the inherited one (behind a prefix: by `env`
  // after it, so that it reaches the other side of an ssh).
  const ChildProcess& start(const std::string& name, const std::string& executable,
                            const std::vector<std::string>& args, const std::string& log_path,
                            const std::vector<std::string>& prefix = {},
                            const std::vector<std::string>& environment = {});
  // Reaps exited children; returns the ones that exited since the last call, each with its log
  // complete (copied up to the child's last write).
  std::vector<ChildProcess> poll() override;
  // Waits up to `grace` for all to exit, then SIGTERM, then SIGKILL after another grace.
  void stop_all(std::chrono::milliseconds grace) override;
  // SIGKILL to a child that is no longer part of the run (fencing a stalled participant the
  // orchestrator declared lost, so it cannot wake up and publish later).
  void kill_child(const std::string& name) override;
  // Children started after this run under SCHED_BATCH (no wake-up preemption): a participant
  // that wakes another by its sample then runs on to its own wait instead of being preempted
  // half-way, one context switch less per hop (docs/performance.md: +3-5 % on every vendor).
  void use_batch_scheduling() { batch_ = true; }
  const std::vector<ChildProcess>& children() const { return children_; }
  std::vector<ChildProcess> snapshot() const override { return children_; }
  std::string what_it_is() const override { return "its process"; }
  std::string last_words(const ChildProcess& c) const override;  // "its log ends: LINE"
  bool all_exited() const;
  // One line per log that lost output: "cannot write PATH: REASON".
  std::vector<std::string> write_errors() const override;

 private:
  struct LogStream {
    int pipe_fd = -1;  // read end; -1 once the child closed it and the log is complete
    int log_fd = -1;
    std::string path;
    std::string error;  // the first failed write
  };
  void pump();  // the copying thread
  void wait_log_complete(const std::string& path, std::chrono::milliseconds limit);
  void stop_pump();

  std::vector<ChildProcess> children_;
  bool batch_ = false;
  mutable std::mutex mu_;
  std::condition_variable log_closed_;
  std::vector<LogStream> logs_;
  int wake_[2] = {-1, -1};  // a byte written here makes the pump look at logs_ again
  bool quit_ = false;
  std::thread pump_thread_;
};

// The last non-empty line of a file (for error messages quoting a child's log).
std::string last_line_of(const std::string& path);

}  // namespace cosim
