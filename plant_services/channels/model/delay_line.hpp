#pragma once
// A pure delay of d co-simulation steps (a transport delay in a sensor or actuator channel,
// cf. the time-delay concern of NASA CR-66904 section IV-F). Unit-agnostic: the delay is
// counted in steps, the values keep their own units. Advanced exactly once per step.
//
// State-space form (cf. Drake's DiscreteTimeDelay, systems/primitives/discrete_time_delay.h),
// for d >= 1, with state z[k] = (z_0, ..., z_{d-1}) the last d inputs, oldest first:
//   z_i[k+1]     = z_{i+1}[k]    for i = 0 .. d-2
//   z_{d-1}[k+1] = u[k]
//   y[k]         = z_0[k]                  => y[k] = u[k-d] for k >= d
//   z_i[0]       = u[0] for all i          => y[k] = u[0] for k < d (the sensor holds its first
//                                             reading instead of inventing a zero)
// For d = 0 there is no state and y[k] = u[k] (direct feedthrough).
// The ring buffer stores z in place: slot `head_` holds z_0, the slot written next.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace cosim {

template <class T>
class DelayLine {
 public:
  // delay_steps = d; capacity = the largest delay the line is sized for (its storage is
  // reserved up front so that push() never allocates after the first call).
  DelayLine(std::size_t delay_steps, std::size_t capacity)
      : delay_(delay_steps), capacity_(capacity) {
    if (delay_steps > capacity) {
      throw std::invalid_argument("DelayLine: delay of " + std::to_string(delay_steps) +
                                  " steps exceeds the capacity of " + std::to_string(capacity) +
                                  " steps");
    }
    buffer_.reserve(delay_steps);
  }

  // Pushes the input of step k and returns the output of step k: the input of step k - d, or
  // the first input ever pushed while k < d.
  T push(const T& input_at_step_k) {
    if (delay_ == 0) return input_at_step_k;
    if (buffer_.empty()) buffer_.assign(delay_, input_at_step_k);  // z_i[0] = u[0]
    T output = buffer_[head_];                                     // y[k] = z_0[k]
    buffer_[head_] = input_at_step_k;                              // becomes z_{d-1}[k+1]
    head_ = (head_ + 1) % delay_;
    return output;
  }

  // Forgets all inputs: the next push() is step 0 again.
  void reset() {
    buffer_.clear();
    head_ = 0;
  }

  std::size_t delay_steps() const noexcept { return delay_; }
  std::size_t capacity() const noexcept { return capacity_; }

 private:
  std::size_t delay_;
  std::size_t capacity_;
  std::vector<T> buffer_;  // empty until the first push
  std::size_t head_ = 0;
};

}  // namespace cosim
