#pragma once
// The receiving end of a channel: what the consumer sees over each step, given the samples sent
// and their fates (delivery_schedule.hpp). The consumer's value at time t is the value of the
// newest sample (by the step it was sent) among those that arrived at or before t; before the
// first arrival it is the first sample's value (an actuator holds its first command, a sensor
// reports x(0)). A sample arriving after a newer one is ignored (superseded).
//
// window(t_k, h) gives the value at t_k and the switches strictly inside (t_k, t_k + h), each at
// its exact arrival offset: an actuator channel passes them on as sub-step parts, so the plant
// integrates the step piecewise (CVODE stopped at each switch). Exactness is in integer
// nanoseconds; nothing depends on wall time.
#include <algorithm>
#include <vector>

#include "cosim/types/sample_header.hpp"
#include "delivery_schedule.hpp"

namespace cosim {

template <class T>
class ImpairedLink {
 public:
  struct Window {
    T at_start{};
    std::vector<OffsetValue<T>> switches;  // offsets in (0, h), increasing
  };

  // Sends a sample whose value is `sent`; `arriving` is what reaches the consumer (zeros for a
  // sample lost under on_loss: zero). The first sample's value is held before any arrival.
  void send(const SampleFate& fate, const T& sent, const T& arriving) {
    if (!have_value_) {
      current_ = sent;
      have_value_ = true;
    }
    const T& value = arriving;
    if (!fate.arrives) return;
    const Pending p{fate.arrival_ns, fate.step, value};
    // Arrival order; at one instant the newest first, so the older ones are superseded.
    auto pos = std::upper_bound(pending_.begin(), pending_.end(), p, earlier);
    pending_.insert(pos, p);
  }

  // The consumer's view of [t0, t0 + h). Call once per step, in step order, after send() of the
  // samples of that step.
  Window window(SimTimeNs t0, SimTimeNs h) {
    Window w;
    std::size_t i = 0;
    for (; i < pending_.size() && pending_[i].arrival_ns <= t0; ++i) apply(pending_[i]);
    w.at_start = current_;
    for (; i < pending_.size() && pending_[i].arrival_ns < t0 + h; ++i)
      if (apply(pending_[i])) w.switches.push_back({pending_[i].arrival_ns - t0, current_});
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(i));
    return w;
  }

  std::size_t pending() const { return pending_.size(); }

 private:
  struct Pending {
    SimTimeNs arrival_ns;
    StepIndex step;
    T value;
  };
  static bool earlier(const Pending& a, const Pending& b) {
    return a.arrival_ns != b.arrival_ns ? a.arrival_ns < b.arrival_ns : a.step > b.step;
  }
  bool apply(const Pending& p) {
    if (p.step <= newest_) return false;  // superseded
    newest_ = p.step;
    current_ = p.value;
    return true;
  }

  std::vector<Pending> pending_;  // sent, not yet arrived, in arrival order
  T current_{};
  bool have_value_ = false;
  StepIndex newest_ = -1;
};

}  // namespace cosim
