#pragma once
// The CPU time a participant's own step handlers (outputs(), update()) take, for `cosim bench
// --inproc`: the models' cost, the floor of what a step can cost. Measured with the calling
// thread's CPU clock, so time the thread spends descheduled (two cores, five participants) is
// not counted. Off unless $COSIM_MEASURE_HANDLERS is set: reading a thread's CPU clock is a
// system call, two per handler call, which would slow the runs it measures. When on, each
// participant reports the total at its last step as an event of kind kHandlerCpuEvent, which
// the orchestrator turns into "handler_cpu_us_per_step" of that participant in manifest.json.
#include <time.h>

#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace cosim {

inline constexpr std::string_view kHandlerCpuEvent = "handler_cpu";

class HandlerCpu {
 public:
  HandlerCpu() : on_(std::getenv("COSIM_MEASURE_HANDLERS") != nullptr) {}
  bool on() const { return on_; }
  std::int64_t total_ns() const { return total_ns_; }
  template <class F>
  void run(F&& f) {
    if (!on_) {
      f();
      return;
    }
    const std::int64_t t0 = now_ns();
    f();  // an exception fails the step: nothing more is reported
    total_ns_ += now_ns() - t0;
  }

 private:
  static std::int64_t now_ns() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
  }
  bool on_;
  std::int64_t total_ns_ = 0;
};

}  // namespace cosim
