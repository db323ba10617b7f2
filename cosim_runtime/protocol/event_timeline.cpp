#include "cosim/protocol/event_timeline.hpp"

#include <stdexcept>
#include <string>

namespace cosim::protocol {

EventTimeline::Added EventTimeline::add(StepIndex step, StepIndex next_step, bool has_value) {
  if (next_step <= step) return Added::bad_promise;
  // A promise already held says nothing comes before `promised_`: a sample below it arrives
  // after consumers may have read those steps as settled, so it cannot count.
  if (step < promised_) return Added::broke_promise;
  promised_ = next_step;
  if (has_value) values_.insert(step);
  return Added::accepted;
}

std::optional<StepIndex> EventTimeline::value_step(StepIndex k) const {
  auto it = values_.upper_bound(k);
  if (it == values_.begin()) return std::nullopt;
  return *std::prev(it);
}

void EventTimeline::drop_before(StepIndex k) {
  const auto holding = value_step(k);
  if (!holding) return;
  values_.erase(values_.begin(), values_.find(*holding));
}

void EventPromise::check(StepIndex step, StepIndex next_step) const {
  if (step < promised_)
    throw std::logic_error("event sample of step " + std::to_string(step) +
                           " breaks the promise of no sample before step " +
                           std::to_string(promised_));
  if (step <= last_step_)
    throw std::logic_error("a second event sample for step " + std::to_string(step));
  if (next_step <= step)
    throw std::logic_error("event sample of step " + std::to_string(step) +
                           " promises its next sample at step " + std::to_string(next_step) +
                           ", not after it");
}

void EventPromise::sent(StepIndex step, StepIndex next_step) {
  check(step, next_step);
  promised_ = next_step;
  last_step_ = step;
}

}  // namespace cosim::protocol
