// tendon_actuator: the tendon arm's motor-current channel (AI Memo 617), with every impairment
// of a channel: the currents sent at t_k reach the motors at t_k + delay (inside a step if need
// be: the plant integrates the step piecewise), jitter, loss, bias, quantization, saturation.
#include "channel_service.hpp"
#include "cosim/core/service_main.hpp"

int main(int argc, char** argv) {
  return cosim::service_main(
      argc, argv, "tendon_actuator",
      "tendon_actuator: tendon arm currents -> currents through an impaired channel",
      [](cosim::ParticipantRuntime& rt) {
        cosim::configure_channel<cosim::TendonArmCommand, cosim::TendonArmCommand>(
            rt, {cosim::ChannelKind::actuator,
                 "command",
                 "command",
                 {"I1", "I2", "I3", "I4"},
                 [](const cosim::TendonArmCommand& u) { return u; },
                 nullptr});
      });
}
