// cmg_time_optimal: the suboptimal time-optimal law of NASA CR-66904, eqs. (38)-(41) with (26)
// and (27), as a lock-step participant: command of step k from the measurement of step k.
#include <cmath>
#include <stdexcept>

#include "cmg_time_optimal_law.hpp"
#include "cosim/core/service_main.hpp"

int main(int argc, char** argv) {
  return cosim::service_main(
      argc, argv, "cmg_time_optimal", "cmg_time_optimal: CMG time-optimal law, eqs. (38)-(41)",
      [](cosim::ParticipantRuntime& rt) {
        cosim::CmgTimeOptimalLawParameters p;
        p.alpha = rt.settings().get_double("alpha", p.alpha);
        if (p.alpha <= 0) rt.settings().fail("alpha", "must be > 0 (rad/s)");
        const cosim::CmgTimeOptimalLaw law(p);
        auto& meas = rt.input<cosim::CmgMeasurement>("measurement");
        auto& cmd = rt.output<cosim::CmgCommand>("command");
        rt.on_outputs([law, &meas, &cmd](const cosim::StepContext& ctx) {
          const cosim::CmgMeasurement& m = meas.at(ctx.step);
          if (!std::isfinite(m.theta_x) || !std::isfinite(m.theta_y) || !std::isfinite(m.theta3))
            throw std::domain_error("non-finite measurement at step " + std::to_string(ctx.step));
          cmd.publish(ctx, law(m));
        });
      });
}
