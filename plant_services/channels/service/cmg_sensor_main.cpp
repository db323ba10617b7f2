// cmg_sensor: passes the CMG plant state on as a measurement, delayed by delay_steps steps
// (the sensor delay of NASA CR-66904 section IV-F), with optional white Gaussian noise of
// standard deviation noise_std (rad) on the platform angles theta_x, theta_y, theta_z, seeded
// from the run's seed.
#include <memory>

#include "cosim/core/service_main.hpp"
#include "delay_channel_service.hpp"
#include "measurement_noise.hpp"

int main(int argc, char** argv) {
  return cosim::service_main(
      argc, argv, "cmg_sensor",
      "cmg_sensor: CMG state -> measurement, delayed by delay_steps, optional noise_std",
      [](cosim::ParticipantRuntime& rt) {
        const double noise_std = rt.settings().get_double("noise_std", 0.0);
        if (!(noise_std >= 0.0)) rt.settings().fail("noise_std", "must be >= 0 (rad)");
        auto noise =
            std::make_shared<cosim::MeasurementNoise>(noise_std, rt.config().seed, rt.name());
        cosim::configure_delay_channel<cosim::CmgState, cosim::CmgMeasurement>(
            rt, "state", "measurement", [noise](const cosim::CmgState& x) {
              cosim::CmgMeasurement m = cosim::to_measurement(x);
              if (noise->enabled()) {
                m.theta_x += noise->sample();
                m.theta_y += noise->sample();
                m.theta_z += noise->sample();
              }
              return m;
            });
      });
}
