// tendon_actuator: the tendon arm's motor-current channel (AI Memo 617), with every impairment
// of a channel: the currents sent at t_k reach the motors at t_k + delay (inside a step if need
// be: the plant integrates the step piecewise), jitter, loss, bias, quantization, saturation.
#include "channel_service.hpp"
#include "cosim/service_registry/service_entries.hpp"

namespace cosim::services {

const ServiceEntry& tendon_actuator() {
  static const ServiceEntry entry{
      "tendon_actuator",
      "tendon_actuator: tendon arm currents -> currents through an impaired channel",
      [](cosim::ParticipantRuntime& rt) {
        cosim::configure_channel<cosim::TendonArmCommand, cosim::TendonArmCommand>(
            rt, {cosim::ChannelKind::actuator,
                 "command",
                 "command",
                 {"I1", "I2", "I3", "I4"},
                 [](const cosim::TendonArmCommand& u) { return u; },
                 nullptr});
      }};
  return entry;
}

}  // namespace cosim::services
