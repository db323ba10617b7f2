// cmg_actuator: the CMG command channel (NASA CR-66904 section IV-F's actuator delay), with
// every impairment of a channel: any delay (the command sent at t_k takes effect at the plant at
// t_k + delay, inside a step if need be), jitter, loss, bias, quantization, saturation.
#include "channel_service.hpp"
#include "cosim/service_registry/service_entries.hpp"

namespace cosim::services {

const ServiceEntry& cmg_actuator() {
  static const ServiceEntry entry{
      "cmg_actuator", "cmg_actuator: CMG command -> command through an impaired channel",
      [](cosim::ParticipantRuntime& rt) {
        cosim::configure_channel<cosim::CmgCommand, cosim::CmgCommand>(
            rt, {cosim::ChannelKind::actuator,
                 "command",
                 "command",
                 {"u1", "u2", "u3"},
                 [](const cosim::CmgCommand& u) { return u; },
                 nullptr});
      }};
  return entry;
}

}  // namespace cosim::services
