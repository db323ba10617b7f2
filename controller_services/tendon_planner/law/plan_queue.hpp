#pragma once
// The planner process's timing (issue 18), as a plain class: a plan made at request step r goes
// out at r + d (d = planning_delay in steps), plans go out in request order, and after step k
// the planner can promise its event port quiet until the earlier of its next due plan and the
// next step its target input can change (protocol::EventTimeline). With d = 0 a plan goes out
// at the step its target arrived, and the run is the single-process two-phase controller's.
#include <deque>
#include <stdexcept>
#include <utility>

#include "cosim/protocol/event_timeline.hpp"
#include "cosim/sim_time.hpp"

namespace cosim {

template <class Plan>
class PlanQueue {
 public:
  explicit PlanQueue(StepIndex delay_steps) : delay_(delay_steps) {
    if (delay_steps < 0) throw std::invalid_argument("planning delay must be >= 0 steps");
  }
  StepIndex delay_steps() const { return delay_; }
  // A plan requested at step k; returns the step it goes out.
  StepIndex add(StepIndex k, Plan plan) {
    pending_.emplace_back(k + delay_, std::move(plan));
    return k + delay_;
  }
  // The plan that goes out at step k, if any (requests are one per step at most).
  bool due(StepIndex k) const { return !pending_.empty() && pending_.front().first == k; }
  Plan take() {
    Plan p = std::move(pending_.front().second);
    pending_.pop_front();
    return p;
  }
  // What the planner can promise after having handled step k: no plan before the next one due,
  // nor before its target input's own promise (a target arriving there may be planned at once).
  StepIndex quiet_until(StepIndex k, StepIndex target_promise) const {
    StepIndex next = target_promise;
    if (!pending_.empty() && pending_.front().first < next) next = pending_.front().first;
    return next > k ? next : k + 1;
  }

 private:
  StepIndex delay_;
  std::deque<std::pair<StepIndex, Plan>> pending_;  // (step it goes out, plan)
};

}  // namespace cosim
