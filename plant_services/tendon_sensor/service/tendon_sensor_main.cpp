// tendon_sensor: the tendon arm's angle sensors as a channel participant, state -> measurement
// (both TendonArmState, so a controller's `state` input can be wired to it).
//   velocity: measured            pass the plant's velocities on (an ideal sensor)
//   velocity: backward_difference  AI Memo 617 section 7.2, 1b: angles only, velocities from
//                                  backward differences of the measured angles
//   delay_steps: d                 the measurement of step k is the state of step k - d
//                                  (the first state held before), as cmg_sensor
#include <memory>
#include <string>

#include "backward_difference_velocity.hpp"
#include "cosim/core/require_finite.hpp"
#include "cosim/core/service_main.hpp"
#include "delay_line.hpp"

namespace {

void configure(cosim::ParticipantRuntime& rt) {
  const cosim::Settings& s = rt.settings();
  const std::string velocity = s.get_string("velocity", "measured");
  if (velocity != "measured" && velocity != "backward_difference")
    s.fail("velocity",
           "unknown velocity source '" + velocity + "' (known: measured, backward_difference)");
  const bool differences = velocity == "backward_difference";
  const std::int64_t delay = s.get_int("delay_steps", 0);
  if (delay < 0) s.fail("delay_steps", "must be >= 0, got " + std::to_string(delay));
  if (delay > 1024) s.fail("delay_steps", "must be <= 1024, got " + std::to_string(delay));
  auto line = std::make_shared<cosim::DelayLine<cosim::TendonArmState>>(
      static_cast<std::size_t>(delay), std::size_t{1024});
  auto estimator = std::make_shared<cosim::BackwardDifferenceVelocity>();
  auto& in = rt.input<cosim::TendonArmState>("state");
  auto& out = rt.output<cosim::TendonArmState>("measurement");
  rt.on_outputs([=, &in, &out](const cosim::StepContext& ctx) {
    cosim::require_finite(in.at(ctx.step), "state", ctx.step);
    cosim::TendonArmState m = line->push(in.at(ctx.step));
    if (differences) {
      const cosim::TendonState e =
          estimator->push({m.theta, m.phi, m.psi, m.theta_dot, m.phi_dot, m.psi_dot}, ctx.h());
      m.theta_dot = e.theta_dot;
      m.phi_dot = e.phi_dot;
      m.psi_dot = e.psi_dot;
    }
    out.publish(ctx, m);
  });
}

}  // namespace

int main(int argc, char** argv) {
  return cosim::service_main(
      argc, argv, "tendon_sensor",
      "tendon_sensor: tendon arm angles -> measurement; velocities measured or by backward "
      "differences (AI Memo 617 section 7.2, 1b)",
      configure);
}
