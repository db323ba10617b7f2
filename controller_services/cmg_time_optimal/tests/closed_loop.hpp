#pragma once
// A DDS-free closed loop for the tests: the law sees the exact state at each step start,
// its command is held over the step (zero-order hold) while CmgPlantStepper integrates eq. (23).

#include <algorithm>
#include <cmath>
#include <functional>

#include "cmg_plant_stepper.hpp"
#include "cmg_time_optimal_law.hpp"

namespace cosim::testing {

struct ClosedLoopResult {
  double time_to_circle = -1.0;  // first step end with hypot(x1, x3) <= radius; -1 if never
  double time_settled = 0.0;     // end of the last step that ended outside the circle
  CmgState entry_state;          // the state at time_to_circle
  double max_abs_theta1 = 0.0;   // peak |x7|, rad
  double max_abs_theta2 = 0.0;   // peak |x8|, rad
  double max_abs_theta3 = 0.0;   // peak |x9|, rad
  double max_abs_theta_x = 0.0;  // peak |x1|, rad
  double max_abs_theta_y = 0.0;  // peak |x3|, rad
  double max_abs_theta_z_dot = 0.0;
  CmgState final_state;
};

// Runs n_steps of length h from x0, recording peaks at every step end.
inline ClosedLoopResult run_closed_loop(
    const CmgState& x0, double h, int n_steps, double radius,
    const std::function<CmgDisturbance(double)>& disturbance = [](double) {
      return CmgDisturbance{};
    }) {
  CmgTimeOptimalLaw law;
  CmgPlantStepper plant;
  ClosedLoopResult r;
  CmgState x = x0;
  for (int k = 0; k < n_steps; ++k) {
    const double t = k * h;
    const CmgCommand u = law(to_measurement(x));
    x = plant.step(x, u, disturbance(t), t, h);
    const double t_end = (k + 1) * h;
    const bool inside = std::hypot(x.theta_x, x.theta_y) <= radius;
    if (r.time_to_circle < 0.0 && inside) {
      r.time_to_circle = t_end;
      r.entry_state = x;
    }
    if (!inside) r.time_settled = t_end;
    r.max_abs_theta1 = std::max(r.max_abs_theta1, std::abs(x.theta1));
    r.max_abs_theta2 = std::max(r.max_abs_theta2, std::abs(x.theta2));
    r.max_abs_theta3 = std::max(r.max_abs_theta3, std::abs(x.theta3));
    r.max_abs_theta_x = std::max(r.max_abs_theta_x, std::abs(x.theta_x));
    r.max_abs_theta_y = std::max(r.max_abs_theta_y, std::abs(x.theta_y));
    r.max_abs_theta_z_dot = std::max(r.max_abs_theta_z_dot, std::abs(x.theta_z_dot));
  }
  r.final_state = x;
  return r;
}

}  // namespace cosim::testing
