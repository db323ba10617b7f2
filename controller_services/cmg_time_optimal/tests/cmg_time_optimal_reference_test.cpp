// Reference tests of the suboptimal time-optimal law against NASA CR-66904 section IV-C/D:
// the closed loop (eq. 23 plant + eqs. 26, 38-41 law, ZOH, no DDS) compared with the
// double-integrator minimum (Table II's "theoretical optimum") and with Table I.
// Each test names the table/equation it checks and its tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "closed_loop.hpp"
#include "cmg_time_optimal_law.hpp"
#include "double_integrator_min_time.hpp"

namespace cosim {
namespace {

constexpr double kRadius = 1e-5;  // Table II: "region with radius of 1e-5 rad in x1-x3 plane"
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

double alpha_bar() { return CmgTimeOptimalLaw{}.alpha_bar_x(); }  // eq. (37)

CmgState initial(double x1, double x2, double x3, double x4) {
  CmgState x;
  x.theta_x = x1;
  x.theta_x_dot = x2;
  x.theta_y = x3;
  x.theta_y_dot = x4;
  return x;
}

// Section IV-D: disturbances up to 7.5e-4 rad. From (x1, x2) = (7.5e-4, 0), 1 ms ZOH steps:
// the closed loop must enter the 1e-5 rad circle by 1.10 s, and the double-integrator minimum
// (with alpha_bar = alpha H / I_x) to that circle is 1.077 s, checked within 0.5 %.
// "Minimum to the circle" = when the time-optimal trajectory to the origin enters the circle
// (1.1727 s to the origin minus sqrt(2 r / alpha_bar) = 0.0957 s of final braking), the
// reading that gives the report-style 1.077 s. The closed loop may enter a little earlier: it
// switches up to one step late, so it arrives faster than the optimal braking arc.
TEST(CmgTimeOptimalReference, TableII_FromThetaX7p5em4_EntersCircleBy1p10s_Min1p077sWithin0p5pct) {
  const double t_min = double_integrator_time_to_circle(7.5e-4, 0.0, alpha_bar(), kRadius);
  const double t_origin = double_integrator_min_time(7.5e-4, 0.0, alpha_bar());
  const auto r = testing::run_closed_loop(initial(7.5e-4, 0.0, 0.0, 0.0), 1e-3, 1500, kRadius);
  std::printf(
      "from x1 = 7.5e-4 rad: closed loop enters the 1e-5 rad circle at %.4f s "
      "(x2 = %.3e rad/s there; last outside it at %.4f s); double-integrator minimum "
      "to the circle %.4f s (to the origin %.4f s); ratio %.4f; peak |theta1| %.3e, "
      "|theta2| %.3e, |theta3| %.3e rad\n",
      r.time_to_circle, r.entry_state.theta_x_dot, r.time_settled, t_min, t_origin,
      r.time_to_circle / t_min, r.max_abs_theta1, r.max_abs_theta2, r.max_abs_theta3);
  EXPECT_NEAR(t_min, 1.077, 0.005 * 1.077);
  ASSERT_GT(r.time_to_circle, 0.0) << "never entered the circle";
  EXPECT_LE(r.time_to_circle, 1.10);
}

// Table II-like: from other initial states with |x1|, |x3| <= 7.5e-4 rad, the time to reach
// the 1e-5 rad circle in the x1-x3 plane over the double-integrator minimum (both axes on
// their own optimal trajectories) stays <= 1.5 (the report's worst ratio is 1.023/0.702 =
// 1.46). 1 ms ZOH steps.
TEST(CmgTimeOptimalReference, TableII_TimeToCircleOverDoubleIntegratorMinimumAtMost1p5) {
  struct Case {
    double x1, x2, x3, x4;
  };
  const Case cases[] = {
      {7.5e-4, 0.0, 7.5e-4, 0.0},   {-6e-4, 3e-4, 4e-4, -2e-4}, {2e-4, -6e-4, -7.5e-4, 5e-4},
      {-7.5e-4, -4e-4, 0.0, 6e-4},  {5e-4, 5e-4, -5e-4, -5e-4}, {0.0, 8e-4, 7.5e-4, 0.0},
      {-3e-4, 0.0, -7.5e-4, -3e-4},
  };
  const double a = alpha_bar();
  double worst = 0.0;
  for (const Case& c : cases) {
    const double t_min =
        double_integrator_pair_time_to_circle(c.x1, c.x2, a, c.x3, c.x4, a, kRadius);
    const auto r = testing::run_closed_loop(initial(c.x1, c.x2, c.x3, c.x4), 1e-3, 4000, kRadius);
    const double ratio = r.time_to_circle / t_min;
    std::printf(
        "x0 = (%+.1e, %+.1e, %+.1e, %+.1e): closed loop %.3f s, minimum %.3f s, "
        "ratio %.3f\n",
        c.x1, c.x2, c.x3, c.x4, r.time_to_circle, t_min, ratio);
    ASSERT_GT(r.time_to_circle, 0.0) << "never entered the circle";
    EXPECT_LE(ratio, 1.5);
    worst = std::max(worst, ratio);
  }
  std::printf("worst ratio %.3f (report: 1.46)\n", worst);
}

// Section IV-D / Table I: a 25 ft-lb step disturbance about x (Figure 8), 5 ms ZOH steps,
// 2 s, starting at rest at the origin. Bounds asserted:
//  - inner gimbal theta1 within +-0.05 rad;
//  - middle gimbal theta2: the CMG must absorb the momentum 25 * 2 = 50 ft-lb-s, i.e.
//    theta2 ~ 50 / H = 0.05 rad at 2 s, so +-0.05 rad cannot hold exactly; asserted bound
//    0.05 rad * 1.01 (outer-gimbal rotation cos x9 and the eps coupling) + alpha h = 4.4e-4
//    rad (one step of full-rate chatter) = 0.0509 rad;
//  - theta_x within 1e-6 rad, a tenth of Table II's 1e-5 rad target circle (uncontrolled it
//    would reach M t^2 / (2 I_x) = 1.25e-3 rad); what remains is the ZOH bang-bang chatter of
//    order (alpha_bar + M_x/I_x) h^2 = 7e-8 rad times a few steps;
//  - theta_y, disturbed only through the coupling eps2, below Table I's largest deviation,
//    1.6e-5 degrees (Table I gives 1.0e-5 deg for this step case).
TEST(CmgTimeOptimalReference,
     TableI_StepDisturbance25ftlb_GimbalsNear0p05rad_ThetaYBelow1p6em5deg) {
  const double h = 5e-3;
  const auto r = testing::run_closed_loop(CmgState{}, h, 400, kRadius, [](double) {
    return CmgDisturbance{25.0, 0.0, 0.0};
  });
  const double alpha = CmgTimeOptimalLaw{}.parameters().alpha;
  const double theta2_bound = 0.05 * 1.01 + alpha * h;
  std::printf(
      "25 ft-lb step, 2 s: peak |theta1| %.5f rad, |theta2| %.5f rad (bound %.5f), "
      "|theta3| %.5f rad, |theta_x| %.3e rad, |theta_y| %.3e deg (Table I: 1.0e-5); "
      "final theta2 %.5f rad\n",
      r.max_abs_theta1, r.max_abs_theta2, theta2_bound, r.max_abs_theta3, r.max_abs_theta_x,
      r.max_abs_theta_y * kRadToDeg, r.final_state.theta2);
  EXPECT_LE(r.max_abs_theta1, 0.05);
  EXPECT_LE(r.max_abs_theta2, theta2_bound);
  EXPECT_LE(r.max_abs_theta_x, 1e-6);
  EXPECT_LE(r.max_abs_theta_y * kRadToDeg, 1.6e-5);
}

// Section IV-C: the outer gimbal alone (u1 = u2 = 0) is a double integrator x6' = (I/I_z) u3
// with |u3| <= beta = 0.1745 rad/s^2: delta = I beta / I_z = 1.134e-4 rad/s^2 and from
// (x5, x6) = (0, 1.2e-3 rad/s) t_f = (1 + sqrt 2) b / delta = 25.5 s (the report rounds;
// tolerance 0.05 s).
TEST(CmgTimeOptimalReference, SectionIVC_OuterGimbalMinTime25p5sWithin0p05s) {
  const double delta = 13.0 * 0.1745 / 20000.0;
  EXPECT_NEAR(delta, 1.134e-4, 0.0005e-4);
  const double tf = double_integrator_min_time(0.0, 1.2e-3, delta);
  std::printf("outer-gimbal minimum time %.3f s (report: 25.5 s)\n", tf);
  EXPECT_NEAR(tf, 25.5, 0.05);
}

}  // namespace
}  // namespace cosim
