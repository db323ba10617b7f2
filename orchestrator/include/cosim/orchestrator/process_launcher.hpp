#pragma once
// Starts participant processes, watches them, and ends them. Each child's stdout and stderr go
// to its own log file; children get PR_SET_PDEATHSIG so none outlives a killed orchestrator.
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace cosim {

struct ChildProcess {
  std::string name;
  pid_t pid = -1;
  std::string log_path;
  bool exited = false;
  int exit_code = 0;  // valid when exited; 128 + signal when killed by a signal
};

class ProcessLauncher {
 public:
  ProcessLauncher() = default;
  ~ProcessLauncher();  // terminates whatever is still running
  ProcessLauncher(const ProcessLauncher&) = delete;
  ProcessLauncher& operator=(const ProcessLauncher&) = delete;

  // Throws std::runtime_error if the executable does not exist or fork fails.
  const ChildProcess& start(const std::string& name, const std::string& executable,
                            const std::vector<std::string>& args, const std::string& log_path);
  // Reaps exited children; returns the ones that exited since the last call.
  std::vector<ChildProcess> poll();
  // Waits up to `grace` for all to exit, then SIGTERM, then SIGKILL after another grace.
  void stop_all(std::chrono::milliseconds grace);
  // SIGKILL to a child that is no longer part of the run (fencing a stalled participant the
  // orchestrator declared lost, so it cannot wake up and publish later).
  void kill_child(const std::string& name);
  const std::vector<ChildProcess>& children() const { return children_; }
  bool all_exited() const;

 private:
  std::vector<ChildProcess> children_;
};

// The last non-empty line of a file (for error messages quoting a child's log).
std::string last_line_of(const std::string& path);

}  // namespace cosim
