#pragma once
// The paced mode (`cosim run --pace FACTOR`, issue 13): step k is released no earlier than
// t0 + k h / FACTOR of wall-clock time (FACTOR 1 = real time), for runs with real hardware or
// people in the loop, or to see whether a placement keeps up with real time over a link. A step
// that is done after the release time of the next one is a deadline miss; the pacer counts them
// and keeps the worst lateness. Results do not change: pacing only delays grants. No clock of
// its own: the coordinator gives it the times.
#include <chrono>
#include <cstdint>

#include "cosim/sim_time.hpp"

namespace cosim {

class StepPacer {
 public:
  using Clock = std::chrono::steady_clock;

  // factor > 0 (std::invalid_argument otherwise); step_ns > 0.
  StepPacer(double factor, SimTimeNs step_ns);

  void start(Clock::time_point t0) { t0_ = t0; }
  // The earliest wall-clock time step k may be granted.
  Clock::time_point release_time(StepIndex k) const;
  // Step k finished at `at`: late when after the release time of step k + 1.
  void step_done(StepIndex k, Clock::time_point at);

  std::int64_t deadline_misses() const { return misses_; }
  double worst_lateness_s() const { return worst_s_; }
  StepIndex worst_step() const { return worst_step_; }
  double factor() const { return factor_; }

 private:
  double factor_;
  SimTimeNs step_ns_;
  Clock::time_point t0_{};
  std::int64_t misses_ = 0;
  double worst_s_ = 0.0;
  StepIndex worst_step_ = -1;
};

}  // namespace cosim
