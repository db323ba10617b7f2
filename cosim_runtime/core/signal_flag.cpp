#include "cosim/core/signal_flag.hpp"

#include <csignal>

namespace cosim {
namespace {
void handler(int signo) { signal_flag().raise_from_handler(signo); }
}  // namespace

SignalFlag& signal_flag() {
  static SignalFlag flag;
  return flag;
}

void SignalFlag::install() {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace cosim
