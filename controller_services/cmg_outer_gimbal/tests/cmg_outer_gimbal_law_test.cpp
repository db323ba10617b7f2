// Unit tests of the outer-gimbal z-axis law (NASA CR-66904 section IV-C) and of its
// closed-form minimum time.
#include "cmg_outer_gimbal_law.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "double_integrator_min_time.hpp"
#include "outer_gimbal_min_time.hpp"

namespace cosim {
namespace {

CmgState z_state(double x5, double x6) {
  CmgState x;
  x.theta_z = x5;
  x.theta_z_dot = x6;
  return x;
}

TEST(CmgOuterGimbalLaw, DeltaIsIBetaOverIz) {
  const CmgOuterGimbalLaw law;
  EXPECT_DOUBLE_EQ(law.delta(), 13.0 * 0.1745 / 20000.0);
  EXPECT_DOUBLE_EQ(law.delta(), outer_gimbal_delta(13.0, 0.1745, 20000.0));
}

TEST(CmgOuterGimbalLaw, HoldsInnerAndMiddleGimbals) {
  const CmgOuterGimbalLaw law;
  CmgState x = z_state(1e-4, -2e-5);
  x.theta_x = 1e-3;  // x-y states do not matter to this law
  x.theta1 = 0.01;
  const CmgCommand u = law.compute(x);
  EXPECT_EQ(u.u1, 0.0);
  EXPECT_EQ(u.u2, 0.0);
  EXPECT_EQ(law(to_measurement(x)), u);
}

TEST(CmgOuterGimbalLaw, BangBangSignsAroundTheSwitchingCurve) {
  const CmgOuterGimbalLaw law;
  const double beta = law.parameters().beta;
  const double d = law.delta();
  EXPECT_EQ(law.compute(z_state(1e-4, 0.0)).u3, -beta);  // x5 > 0 at rest: push back
  EXPECT_EQ(law.compute(z_state(-1e-4, 0.0)).u3, beta);  // mirror
  EXPECT_EQ(law.compute(z_state(0.0, 1e-3)).u3, -beta);  // the report's case: brake first
  EXPECT_EQ(law.compute(z_state(0.0, 0.0)).u3, 0.0);     // sgn 0 = 0 at the origin
  // Just inside / outside the curve x5 = x6^2/(2 delta) on the x6 < 0 branch.
  const double v = -1e-3;
  const double on = v * v / (2.0 * d);
  EXPECT_EQ(law.compute(z_state(on * 1.001, v)).u3, -beta);
  EXPECT_EQ(law.compute(z_state(on * 0.999, v)).u3, beta);
}

TEST(CmgOuterGimbalLaw, RejectsNonPositiveParameters) {
  EXPECT_THROW(CmgOuterGimbalLaw({.iz = 0.0}), std::invalid_argument);
  EXPECT_THROW(CmgOuterGimbalLaw({.i_gimbals = -1.0}), std::invalid_argument);
  EXPECT_THROW(CmgOuterGimbalLaw({.beta = 0.0}), std::invalid_argument);
  EXPECT_THROW(outer_gimbal_min_time(0.0, 1.0, 0.0), std::invalid_argument);
}

// The closed form (both sides of the curve, and on it) against the generic double-integrator
// minimum time of the time-optimal law's library, to 1e-12 relative.
TEST(OuterGimbalMinTime, MatchesDoubleIntegratorMinimumOnBothSides) {
  const double d = CmgOuterGimbalLaw{}.delta();
  const double cases[][2] = {{0.0, 1.2e-3}, {1e-3, 0.0},    {-1e-3, 0.0},   {5e-4, -4e-4},
                             {-5e-4, 4e-4}, {2e-3, 1e-3},   {-2e-3, -1e-3}, {1e-4, -1e-3},
                             {-1e-4, 1e-3}, {0.0, -1.2e-3}, {0.0, 0.0}};
  for (const auto& c : cases) {
    const double expected = double_integrator_min_time(c[0], c[1], d);
    EXPECT_NEAR(outer_gimbal_min_time(c[0], c[1], d), expected, 1e-12 * (1.0 + expected))
        << "a = " << c[0] << ", b = " << c[1];
  }
  // Exactly on the curve: |b| / delta.
  const double b = -1e-3;
  EXPECT_NEAR(outer_gimbal_min_time(b * b / (2.0 * d), b, d), 1e-3 / d, 1e-9);
}

TEST(OuterGimbalMinTime, MirrorSymmetric) {
  const double d = 1.134e-4;
  EXPECT_DOUBLE_EQ(outer_gimbal_min_time(3e-4, -2e-4, d), outer_gimbal_min_time(-3e-4, 2e-4, d));
}

}  // namespace
}  // namespace cosim
