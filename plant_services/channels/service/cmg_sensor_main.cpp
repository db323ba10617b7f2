// cmg_sensor: passes the CMG plant state on as a measurement, delayed by delay_steps steps
// (the sensor delay of NASA CR-66904 section IV-F).
#include "cosim/core/service_main.hpp"
#include "delay_channel_service.hpp"

int main(int argc, char** argv) {
  return cosim::service_main(
      argc, argv, "cmg_sensor", "cmg_sensor: CMG state -> measurement, delayed by delay_steps",
      [](cosim::ParticipantRuntime& rt) {
        cosim::configure_delay_channel<cosim::CmgState, cosim::CmgMeasurement>(
            rt, "state", "measurement",
            [](const cosim::CmgState& x) { return cosim::to_measurement(x); });
      });
}
