#pragma once
// What an output port of a standby computed and did not send to its consumers, by step: a
// failover inside a lookahead window may promote the standby at a step it has already
// computed, and then those steps' samples must go out (OutputPortBase::republish). A standby
// is at most a window and a step past the step a failover lands on (see
// ParticipantStepper::kMaxPromotionReach), so twice that is kept, the oldest dropped first.
#include <cstddef>
#include <map>
#include <vector>

#include "cosim/protocol/participant_stepper.hpp"
#include "cosim/types/sample_header.hpp"

namespace cosim {

template <class T>
class HeldSamples {
 public:
  // The sample of `step` (all its parts), in place of any held before for that step.
  void hold(StepIndex step, const std::vector<Stamped<T>>& parts) {
    held_[step] = parts;
    trim();
  }
  // One more sample of `step` (an event port may send a value and a promise in one step).
  void add(StepIndex step, const Stamped<T>& s) {
    held_[step].push_back(s);
    trim();
  }
  // Computed as the active instance: nothing held can be promoted any more.
  void clear() { held_.clear(); }
  // Hands every sample of a step >= `from`, in step order, to send(sample), unmarked; then
  // forgets them all.
  template <class Send>
  void send_from(StepIndex from, Send&& send) {
    for (auto it = held_.lower_bound(from); it != held_.end(); ++it)
      for (auto& s : it->second) {
        s.header.shadow = false;
        send(s);
      }
    held_.clear();
  }

 private:
  void trim() {
    while (held_.size() > kSteps) held_.erase(held_.begin());
  }
  static constexpr std::size_t kSteps = 2 * protocol::ParticipantStepper::kMaxPromotionReach;
  std::map<StepIndex, std::vector<Stamped<T>>> held_;
};

}  // namespace cosim
