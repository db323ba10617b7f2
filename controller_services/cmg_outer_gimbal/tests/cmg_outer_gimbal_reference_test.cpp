// Reference tests of the outer-gimbal z-axis law against NASA CR-66904 section IV-C:
// delta = I beta / I_z, the example t_f = (1 + sqrt 2) b / delta = 25.5 s, and the closed loop
// (eq. 23 plant via CmgPlantStepper, u held over each step, no DDS) arriving at the closed-form
// minimum time. Each test names what it checks and its tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cmg_outer_gimbal_law.hpp"
#include "cmg_plant_stepper.hpp"
#include "outer_gimbal_min_time.hpp"

namespace cosim {
namespace {

// Section IV-C: delta = I beta / I_z = 1.134e-4 rad/s^2 (printed to 4 digits: within 0.05 %).
TEST(CmgOuterGimbalReference, SectionIVC_DeltaIs1p134em4) {
  EXPECT_NEAR(CmgOuterGimbalLaw{}.delta(), 1.134e-4, 0.0005 * 1.134e-4);
}

// Section IV-C: (a, b) = (0, 1.2e-3 rad/s) gives t_f = (1 + sqrt 2) b / delta, printed 25.5 s;
// with delta = 13 * 0.1745 / 20000 it is 25.54 s (checked to 0.01 s, and to 0.1 s of 25.5).
TEST(CmgOuterGimbalReference, SectionIVC_ReportExampleIs25p5s) {
  const double d = CmgOuterGimbalLaw{}.delta();
  const double tf = outer_gimbal_min_time(0.0, 1.2e-3, d);
  std::printf("t_f(0, 1.2e-3 rad/s) = %.4f s (delta = %.5e rad/s^2)\n", tf, d);
  EXPECT_NEAR(tf, (1.0 + std::sqrt(2.0)) * 1.2e-3 / d, 1e-9);
  EXPECT_NEAR(tf, 25.54, 0.01);
  EXPECT_NEAR(tf, 25.5, 0.1);
}

struct Arrival {
  double time = -1.0;  // first step end inside the target box; -1 if never
  CmgState state;
};

// Closed loop: the law sees the exact state at each step start; its command is held over the
// step (zero-order hold) while CmgPlantStepper integrates eq. (23).
// Tolerance ("at the origin"): |x6| < delta h and |x5| < 1e-6 rad + 2 V h, where V is the speed
// at the switch of the closed-form trajectory, sqrt(|a| delta + b^2/2). Why: the ZOH law switches
// up to one step late; on the first arc the switching function s = x5 + x6|x6|/(2 delta) moves at
// |ds/dt| = 2|x6| = 2V as it reaches the curve, so the final arc can lie up to 2 V h beyond the
// curve and the loop overshoots x5 = 0 by that much before coming back (seen: 1.2e-6 rad with
// 1 ms steps from (5e-3, 6e-4), 7.4e-6 rad with 5 ms steps from (0, 1.2e-3)). And x6 changes by
// exactly delta h per step, so some step end has |x6| < delta h as it crosses zero.
Arrival run_to_origin(double a, double b, double h, double t_max) {
  const CmgOuterGimbalLaw law;
  CmgPlantStepper plant;
  const double d = law.delta();
  const double x6_tol = d * h;
  const double x5_tol = 1e-6 + 2.0 * std::sqrt(std::abs(a) * d + 0.5 * b * b) * h;
  CmgState x;
  x.theta_z = a;
  x.theta_z_dot = b;
  const int n = static_cast<int>(std::ceil(t_max / h));
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    x = plant.step(x, law(to_measurement(x)), CmgDisturbance{}, t, h);
    if (std::abs(x.theta_z) < x5_tol && std::abs(x.theta_z_dot) < x6_tol) {
      return {(k + 1) * h, x};
    }
  }
  return {};
}

// Section IV-C closed-form t_f against the closed loop, within 1 %, for the report's case and
// cases on both sides of the switching curve x5 = -x6|x6|/(2 delta), with 1 ms and 5 ms steps.
TEST(CmgOuterGimbalReference, SectionIVC_ClosedLoopArrivesAtClosedFormTimeWithin1pct) {
  const double d = CmgOuterGimbalLaw{}.delta();
  struct Case {
    double a, b;
  };
  const Case cases[] = {
      {0.0, 1.2e-3},   // the report's example (above the curve)
      {0.0, -1.2e-3},  // its mirror (below)
      {1e-2, 0.0},     // above, at rest
      {-1e-2, 0.0},    // below, at rest
      {5e-3, 6e-4},    // above, moving away
      {-4e-3, 5e-4},   // below, moving toward 0 but not fast enough to need braking
      {1e-3, -6e-4},   // below the curve on the x6 < 0 branch: too fast, brakes first
      {-1e-3, 6e-4},   // above the curve on the x6 > 0 branch
  };
  for (const double h : {1e-3, 5e-3}) {
    for (const Case& c : cases) {
      const double s = c.a + c.b * std::abs(c.b) / (2.0 * d);
      const double tf = outer_gimbal_min_time(c.a, c.b, d);
      const Arrival r = run_to_origin(c.a, c.b, h, 1.5 * tf + 1.0);
      std::printf(
          "h = %g s, (a, b) = (%+.1e rad, %+.1e rad/s), side %s: closed form %.3f s, closed loop "
          "%.3f s (%+.3f %%), end (x5, x6) = (%+.2e, %+.2e)\n",
          h, c.a, c.b, s > 0 ? "+" : "-", tf, r.time, 100.0 * (r.time - tf) / tf, r.state.theta_z,
          r.state.theta_z_dot);
      ASSERT_GT(r.time, 0.0) << "never reached the origin box";
      EXPECT_NEAR(r.time, tf, 0.01 * tf);
    }
  }
}

}  // namespace
}  // namespace cosim
