#pragma once
// The run events of a service that runs a TwoPhaseSupervisor (tendon_two_phase,
// tendon_plan_executor): `phase` when phase 2 (the LQR of eq. 6.3) takes over, with the error
// then, and `saturation` the first time each motor's current is clamped in phase 2 (eq. 5.13).
#include <array>
#include <string>

#include "cosim/core/participant_runtime.hpp"
#include "two_phase_supervisor.hpp"

namespace cosim {

class TwoPhaseEvents {
 public:
  // `first_time`: how the saturation event says it is the first ("first time").
  explicit TwoPhaseEvents(std::string first_time) : first_time_(std::move(first_time)) {}
  // After supervisor.step(ctx.t_ns, x(m)) gave `out`.
  void after_step(ParticipantRuntime& rt, const StepContext& ctx, const TwoPhaseOutput& out,
                  const TwoPhaseSupervisor& supervisor, const TendonArmState& m);
  // A new plan: its saturations are reported again.
  void new_plan() { saturated_once_ = {}; }

 private:
  std::string first_time_;
  std::array<bool, 4> saturated_once_{};
};

}  // namespace cosim
