// tendon_sensor: the tendon arm's angle sensors as a channel participant, state -> measurement
// (both TendonArmState, so a controller's `state` input can be wired to it), with every
// impairment of a channel (delay, jitter, loss, noise, bias, quantization, saturation; a scalar
// noise_std applies to theta, phi, psi).
//   velocity: measured             pass the plant's velocities on (an ideal sensor)
//   velocity: backward_difference  AI Memo 617 section 7.2, 1b: angles only, velocities from
//                                  backward differences of the angles the consumer receives
#include <memory>
#include <string>

#include "backward_difference_velocity.hpp"
#include "channel_service.hpp"
#include "cosim/service_registry/service_entries.hpp"

namespace {

void configure(cosim::ParticipantRuntime& rt) {
  const cosim::Settings& s = rt.settings();
  const std::string velocity = s.get_string("velocity", "measured");
  if (velocity != "measured" && velocity != "backward_difference")
    s.fail("velocity",
           "unknown velocity source '" + velocity + "' (known: measured, backward_difference)");
  std::function<void(cosim::TendonArmState&, const cosim::StepContext&)> finish;
  if (velocity == "backward_difference") {
    auto estimator = std::make_shared<cosim::BackwardDifferenceVelocity>();
    finish = [estimator](cosim::TendonArmState& m, const cosim::StepContext& ctx) {
      const cosim::TendonState e =
          estimator->push({m.theta, m.phi, m.psi, m.theta_dot, m.phi_dot, m.psi_dot}, ctx.h());
      m.theta_dot = e.theta_dot;
      m.phi_dot = e.phi_dot;
      m.psi_dot = e.psi_dot;
    };
  }
  cosim::configure_channel<cosim::TendonArmState, cosim::TendonArmState>(
      rt, {cosim::ChannelKind::sensor,
           "state",
           "measurement",
           {"theta", "phi", "psi"},
           [](const cosim::TendonArmState& x) { return x; },
           finish});
}

}  // namespace

namespace cosim::services {

const ServiceEntry& tendon_sensor() {
  static const ServiceEntry entry{
      "tendon_sensor",
      "tendon_sensor: tendon arm angles -> measurement through an impaired channel; velocities "
      "measured or by backward differences (AI Memo 617 section 7.2, 1b)",
      configure};
  return entry;
}

}  // namespace cosim::services
