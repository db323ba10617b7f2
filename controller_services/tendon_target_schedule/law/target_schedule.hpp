#pragma once
// A list of set-point commands at given times, on the run's step grid: what
// tendon_target_schedule sends on its event port. A time that falls between two steps takes
// effect at the next step (t_k >= at), so the schedule never acts early. Each entry knows the
// step of the one after it, which is the promise the event port carries (event_timeline.hpp):
// between two targets the port sends nothing.
#include <cstdint>
#include <optional>
#include <vector>

#include "cosim/protocol/event_timeline.hpp"
#include "cosim/sim_time.hpp"
#include "tendon_setpoint.hpp"

namespace cosim {

struct ScheduledTarget {
  SimTimeNs at_ns = 0;
  TendonJointSetpoint target;  // rad
};

class TargetSchedule {
 public:
  struct Entry {
    std::int64_t id = 0;  // 1, 2, ... in time order
    StepIndex step = 0;
    TendonJointSetpoint target;
  };
  // Throws std::invalid_argument for an empty list, a negative time, times not strictly
  // increasing, a non-positive step, or two entries that fall on the same step (naming them).
  TargetSchedule(const std::vector<ScheduledTarget>& targets, SimTimeNs step_ns);

  // The entry that takes effect at step k, if any.
  const Entry* at(StepIndex k) const;
  // The step of the first entry after step k, or protocol::kNoMoreEvents.
  StepIndex next_after(StepIndex k) const;
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace cosim
