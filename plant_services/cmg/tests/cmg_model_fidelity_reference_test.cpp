// Reference tests of plant fidelity, NASA CR-66904: "the suboptimal control laws are derived for
// the simplified equations, and these control laws performed very well for the original
// equations". The time-optimal law (eqs. 26, 38-41, designed on eq. 23) closes the loop around
// each plant model, "simplified" (eq. 23), "nonlinear" (eqs. 110-112 + 20) and
// "gimbal_inertia" (eqs. 10-12 / 16-18 + 20), with the law's command held over each step
// (ZOH) and the exact state measured at each step start, as in
// controller_services/cmg_time_optimal/tests/closed_loop.hpp (which always uses eq. 23).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <string_view>

#include "cmg_model_factory.hpp"
#include "cmg_plant_stepper.hpp"
#include "cmg_time_optimal_law.hpp"
#include "double_integrator_min_time.hpp"

namespace cosim {
namespace {

constexpr double kRadius = 1e-5;  // Table II: "region with radius of 1e-5 rad in x1-x3 plane"
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct LoopResult {
  double time_to_circle = -1.0;  // first step end with hypot(x1, x3) <= kRadius; -1 if never
  double max_abs_theta_x = 0.0;  // rad
  double max_abs_theta_y = 0.0;  // rad
  double max_abs_theta2 = 0.0;   // rad
};

LoopResult run_loop(const std::string& model, const CmgState& x0, double h, int n_steps,
                    const CmgDisturbance& d) {
  const CmgTimeOptimalLaw law;
  CmgPlantStepper plant(model);
  LoopResult r;
  CmgState x = x0;
  for (int k = 0; k < n_steps; ++k) {
    x = plant.step(x, law(to_measurement(x)), d, k * h, h);
    if (r.time_to_circle < 0.0 && std::hypot(x.theta_x, x.theta_y) <= kRadius) {
      r.time_to_circle = (k + 1) * h;
    }
    r.max_abs_theta_x = std::max(r.max_abs_theta_x, std::abs(x.theta_x));
    r.max_abs_theta_y = std::max(r.max_abs_theta_y, std::abs(x.theta_y));
    r.max_abs_theta2 = std::max(r.max_abs_theta2, std::abs(x.theta2));
  }
  return r;
}

// Table II / section IV-D: from (x1, x2) = (7.5e-4, 0), 1 ms steps, each plant enters the
// 1e-5 rad circle in (x1, x3) within 1.5 x the double-integrator minimum to the circle
// (1.077 s with alpha_bar = alpha H / I_x, eq. 37; the report's worst Table II ratio is 1.46).
TEST(CmgModelFidelityReference, TableII_FromThetaX7p5em4_EveryPlantEntersCircleWithin1p5xMin) {
  CmgState x0;
  x0.theta_x = 7.5e-4;
  const double t_min =
      double_integrator_time_to_circle(7.5e-4, 0.0, CmgTimeOptimalLaw{}.alpha_bar_x(), kRadius);
  EXPECT_NEAR(t_min, 1.077, 0.005 * 1.077);
  std::printf("Table II, x0 = (7.5e-4, 0), 1 ms ZOH; double-integrator minimum %.4f s\n", t_min);
  std::printf("  %-15s %12s %8s %14s\n", "model", "t_circle [s]", "ratio", "peak|th_y| rad");
  for (std::string_view m : kCmgModelNames) {
    const LoopResult r = run_loop(std::string(m), x0, 1e-3, 3000, CmgDisturbance{});
    std::printf("  %-15s %12.4f %8.4f %14.3e\n", std::string(m).c_str(), r.time_to_circle,
                r.time_to_circle / t_min, r.max_abs_theta_y);
    ASSERT_GT(r.time_to_circle, 0.0) << m << ": never entered the circle";
    EXPECT_LE(r.time_to_circle, 1.5 * t_min) << m;
  }
}

// Table I: a 25 ft-lb step disturbance about x, 5 ms steps, 1.9 s from rest at the origin:
// theta_y (disturbed only through the coupling) stays below Table I's largest deviation,
// 1.6e-5 degrees (the report gives 1.0e-5 deg for the step case), for every plant.
// 1.9 s keeps theta2 ~ 25 t / H below 0.05 rad (section IV-D's expected gimbal deviations).
TEST(CmgModelFidelityReference, TableI_Step25ftlb_ThetaYBelow1p6em5degForEveryPlant) {
  std::printf("Table I, M_x = 25 ft-lb step, 5 ms ZOH, 1.9 s (Table I: 1.0e-5 deg)\n");
  std::printf("  %-15s %16s %16s %12s\n", "model", "max|th_y| [deg]", "max|th_x| [rad]",
              "max|th2|");
  for (std::string_view m : kCmgModelNames) {
    const LoopResult r = run_loop(std::string(m), CmgState{}, 5e-3, 380, CmgDisturbance{25.0});
    std::printf("  %-15s %16.3e %16.3e %12.5f\n", std::string(m).c_str(),
                r.max_abs_theta_y * kRadToDeg, r.max_abs_theta_x, r.max_abs_theta2);
    EXPECT_LE(r.max_abs_theta_y * kRadToDeg, 1.6e-5) << m;
  }
}

}  // namespace
}  // namespace cosim
