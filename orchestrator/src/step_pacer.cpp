#include "cosim/orchestrator/step_pacer.hpp"

#include <cmath>
#include <stdexcept>

namespace cosim {

StepPacer::StepPacer(double factor, SimTimeNs step_ns) : factor_(factor), step_ns_(step_ns) {
  if (!(factor > 0) || !std::isfinite(factor))
    throw std::invalid_argument("--pace must be a positive number (1 = real time)");
  if (step_ns <= 0) throw std::invalid_argument("the step must be positive");
}

StepPacer::Clock::time_point StepPacer::release_time(StepIndex k) const {
  // In double: k h / factor for long runs at any factor, rounded to the clock's nanoseconds.
  const double ns = static_cast<double>(k) * static_cast<double>(step_ns_) / factor_;
  return t0_ + std::chrono::nanoseconds(static_cast<std::int64_t>(std::llround(ns)));
}

void StepPacer::step_done(StepIndex k, Clock::time_point at) {
  const auto due = release_time(k + 1);
  if (at <= due) return;
  ++misses_;
  const double late = std::chrono::duration<double>(at - due).count();
  if (late > worst_s_) {
    worst_s_ = late;
    worst_step_ = k;
  }
}

}  // namespace cosim
