#pragma once
#include <atomic>

namespace cosim {

// SIGINT/SIGTERM set a flag that every wait loop checks (a handler may do nothing else safely).
class SignalFlag {
 public:
  void install();  // installs handlers for SIGINT and SIGTERM
  bool raised() const { return raised_.load(); }
  int signal_number() const { return signo_.load(); }
  void raise_from_handler(int signo) {
    signo_.store(signo);
    raised_.store(true);
  }

 private:
  std::atomic<bool> raised_{false};
  std::atomic<int> signo_{0};
};

SignalFlag& signal_flag();

}  // namespace cosim
