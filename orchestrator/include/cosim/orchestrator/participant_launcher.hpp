#pragma once
// What a run needs from whatever starts its participants, whether as processes
// (ProcessLauncher) or as threads of this process (InprocLauncher, `cosim run --inproc`):
// who ended and how, a way to end the rest, and what each said last.
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace cosim {

struct ChildProcess {
  std::string name;
  pid_t pid = -1;  // -1 for a thread of this process
  std::string log_path;
  bool exited = false;
  int exit_code = 0;  // valid when exited; 128 + signal when killed by a signal
};

class ParticipantLauncher {
 public:
  virtual ~ParticipantLauncher() = default;
  // The participants that ended since the last call.
  virtual std::vector<ChildProcess> poll() = 0;
  // Waits up to `grace` for all to end, then makes the rest end (as far as it can).
  virtual void stop_all(std::chrono::milliseconds grace) = 0;
  // Ends a participant that is no longer part of the run (fencing one declared lost).
  virtual void kill_child(const std::string& name) = 0;
  virtual std::vector<ChildProcess> snapshot() const = 0;  // everyone started, as of now
  // What it is, for messages: "its process", "its thread".
  virtual std::string what_it_is() const = 0;
  // Its last words for a message about its end ("its log ends: ..."), or "".
  virtual std::string last_words(const ChildProcess& c) const = 0;
  // One line per log that lost output: "cannot write PATH: REASON".
  virtual std::vector<std::string> write_errors() const = 0;
};

}  // namespace cosim
