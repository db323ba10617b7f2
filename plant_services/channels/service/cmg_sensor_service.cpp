// cmg_sensor: the CMG platform's sensors (NASA CR-66904 section IV-F's sensor delay): the plant
// state as a measurement through an impaired channel. Any delay (the measurement of step k is
// x(t_k - delay), sampled between steps by the plant when the delay is not a whole number of
// steps), jitter, loss, bias, quantization, saturation, and white Gaussian noise (`noise_std`: a
// number applies to theta_x, theta_y, theta_z, rad), all seeded from the run's seed.
#include "channel_service.hpp"
#include "cosim/service_registry/service_entries.hpp"

namespace cosim::services {

const ServiceEntry& cmg_sensor() {
  static const ServiceEntry entry{
      "cmg_sensor",
      "cmg_sensor: CMG state -> measurement through an impaired channel (delay, jitter, loss, "
      "noise, bias, quantization, saturation)",
      [](cosim::ParticipantRuntime& rt) {
        cosim::configure_channel<cosim::CmgState, cosim::CmgMeasurement>(
            rt, {cosim::ChannelKind::sensor,
                 "state",
                 "measurement",
                 {"theta_x", "theta_y", "theta_z"},
                 [](const cosim::CmgState& x) { return cosim::to_measurement(x); },
                 nullptr});
      }};
  return entry;
}

}  // namespace cosim::services
