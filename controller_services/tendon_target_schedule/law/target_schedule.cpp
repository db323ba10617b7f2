#include "target_schedule.hpp"

#include <stdexcept>
#include <string>

namespace cosim {

TargetSchedule::TargetSchedule(const std::vector<ScheduledTarget>& targets, SimTimeNs step_ns) {
  if (step_ns <= 0) throw std::invalid_argument("target schedule: the step must be positive");
  if (targets.empty()) throw std::invalid_argument("target schedule: no target in it");
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const SimTimeNs at = targets[i].at_ns;
    if (at < 0)
      throw std::invalid_argument("target schedule: entry " + std::to_string(i) +
                                  " is at a negative time");
    if (i > 0 && at <= targets[i - 1].at_ns)
      throw std::invalid_argument("target schedule: entry " + std::to_string(i) +
                                  " is not later than entry " + std::to_string(i - 1));
    const StepIndex step = (at + step_ns - 1) / step_ns;  // the first step with t_k >= at
    if (!entries_.empty() && entries_.back().step == step)
      throw std::invalid_argument("target schedule: entries " + std::to_string(i - 1) + " and " +
                                  std::to_string(i) + " fall on the same step " +
                                  std::to_string(step));
    entries_.push_back({static_cast<std::int64_t>(i + 1), step, targets[i].target});
  }
}

const TargetSchedule::Entry* TargetSchedule::at(StepIndex k) const {
  for (const Entry& e : entries_)
    if (e.step == k) return &e;
  return nullptr;
}

StepIndex TargetSchedule::next_after(StepIndex k) const {
  for (const Entry& e : entries_)
    if (e.step > k) return e.step;
  return protocol::kNoMoreEvents;
}

}  // namespace cosim
