// Unit tests of the suboptimal time-optimal law, eqs. (26), (27), (38)-(41): signs (the law
// must drive the platform toward the origin through eq. 28), sgn(0) = 0, the switching curve
// and the u3 choice of eq. (26).
#include "cmg_time_optimal_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cmg_simplified_model.hpp"

namespace cosim {
namespace {

constexpr double kAlpha = std::numbers::pi / 36.0;
constexpr double kAlphaBar = kAlpha * 1000.0 / 40000.0;  // eq. (37): alpha H / I_x

TEST(CmgTimeOptimalLaw, AlphaBarIsAlphaHOverIx) {
  const CmgTimeOptimalLaw law;
  EXPECT_DOUBLE_EQ(law.alpha_bar_x(), kAlphaBar);
  EXPECT_DOUBLE_EQ(law.alpha_bar_y(), kAlphaBar);
  EXPECT_NEAR(law.alpha_bar_x(), 2.1817e-3, 1e-7);
}

// sgn(0) = 0: at the origin every switching function is 0, so the command is exactly zero.
TEST(CmgTimeOptimalLaw, CommandsNothingAtTheOrigin) {
  const CmgCommand u = CmgTimeOptimalLaw{}(CmgMeasurement{});
  EXPECT_EQ(u.u1, 0.0);
  EXPECT_EQ(u.u2, 0.0);
  EXPECT_EQ(u.u3, 0.0);
}

// x1 > 0 at rest, x9 = 0: eq. (38) sgn = +1, eq. (39) sgn = 0, so u1 = 0 and u2 = alpha
// (eqs. 40, 41); through eq. (23) x2' = -H/I_x u2 = -alpha_bar: toward the origin (eq. 28).
TEST(CmgTimeOptimalLaw, DrivesThetaXTowardTheOrigin) {
  CmgMeasurement m;
  m.theta_x = 7.5e-4;
  const CmgCommand u = CmgTimeOptimalLaw{}(m);
  EXPECT_EQ(u.u1, 0.0);
  EXPECT_DOUBLE_EQ(u.u2, kAlpha);
  const CmgState dx = CmgSimplifiedModel{}.derivatives(to_state(m), u, {});
  EXPECT_DOUBLE_EQ(dx.theta_x_dot, -kAlphaBar);
  EXPECT_EQ(dx.theta_y_dot, 0.0);

  m.theta_x = -7.5e-4;
  const CmgState dx2 = CmgSimplifiedModel{}.derivatives(to_state(m), CmgTimeOptimalLaw{}(m), {});
  EXPECT_DOUBLE_EQ(dx2.theta_x_dot, kAlphaBar);
}

// x3 > 0 at rest, x9 = 0: u1 = -alpha cos 0 = -alpha (eq. 40), so x4' = H/I_y u1 = -alpha_bar.
TEST(CmgTimeOptimalLaw, DrivesThetaYTowardTheOrigin) {
  CmgMeasurement m;
  m.theta_y = 3e-4;
  const CmgCommand u = CmgTimeOptimalLaw{}(m);
  EXPECT_DOUBLE_EQ(u.u1, -kAlpha);
  EXPECT_EQ(u.u2, 0.0);
  const CmgState dx = CmgSimplifiedModel{}.derivatives(to_state(m), u, {});
  EXPECT_DOUBLE_EQ(dx.theta_y_dot, -kAlphaBar);
}

// With the outer gimbal rotated (x9 = 1 rad) and coupling present, eqs. (40), (41) invert
// eq. (27): W1 = alpha_bar sgn(38), W2 = alpha_bar sgn(39), so eq. (28) gives
// x2' = -(eps1 + W1), x4' = -(eps2 + W2) exactly as the model computes them.
TEST(CmgTimeOptimalLaw, InvertsEq27AtARotatedOuterGimbal) {
  CmgMeasurement m;
  m.theta_x = 2e-4;
  m.theta_y = -5e-4;
  m.theta1 = 0.02;
  m.theta2 = -0.01;
  m.theta3 = 1.0;
  m.theta3_dot = 0.05;
  const CmgCommand u = CmgTimeOptimalLaw{}(m);
  const double eps1 = m.theta3_dot * (m.theta1 * std::cos(1.0) - m.theta2 * std::sin(1.0)) / 40.0;
  const double eps2 = m.theta3_dot * (m.theta2 * std::cos(1.0) + m.theta1 * std::sin(1.0)) / 40.0;
  const CmgState dx = CmgSimplifiedModel{}.derivatives(to_state(m), u, {});
  EXPECT_NEAR(dx.theta_x_dot, -(eps1 + kAlphaBar), 1e-18);
  EXPECT_NEAR(dx.theta_y_dot, -(eps2 - kAlphaBar), 1e-18);
  // eq. (26): u3 cancels the z torque, x6' = 0 (up to rounding).
  EXPECT_NEAR(dx.theta_z_dot, 0.0, 1e-19);
  EXPECT_DOUBLE_EQ(u.u3, -(1000.0 / 13.0) * (m.theta1 * u.u1 + m.theta2 * u.u2));
}

// On the derived switching curve of eq. (38), x1 = x2^2 / (2 (alpha_bar - eps1)) for x1 > 0,
// x2 < 0, the switching function is zero (up to rounding): tiny moves across it flip W1.
TEST(CmgTimeOptimalLaw, SwitchingCurveIncludesTheCouplingTerm) {
  CmgMeasurement m;
  m.theta1 = 0.03;
  m.theta3_dot = 0.05;  // eps1 = 0.05 * 0.03 / 40 = 3.75e-5 rad/s^2
  const double eps1 = 3.75e-5;
  m.theta_x_dot = -1e-3;
  const double on_curve = 1e-6 / (2.0 * (kAlphaBar - eps1));
  m.theta_x = on_curve * (1.0 + 1e-9);
  const double w_above = CmgTimeOptimalLaw{}(m).u2;  // sgn(38) = +1 -> u2 = +alpha
  m.theta_x = on_curve * (1.0 - 1e-9);
  const double w_below = CmgTimeOptimalLaw{}(m).u2;  // sgn(38) = -1 -> u2 = -alpha
  EXPECT_DOUBLE_EQ(w_above, kAlpha);
  EXPECT_DOUBLE_EQ(w_below, -kAlpha);

  // The as-printed denominator, 2 alpha_bar - eps1, puts the curve elsewhere.
  CmgTimeOptimalLawParameters p;
  p.denominator = SwitchingDenominator::kAsPrinted;
  m.theta_x = on_curve * (1.0 - 1e-9);
  EXPECT_DOUBLE_EQ(CmgTimeOptimalLaw{p}(m).u2, kAlpha);
}

TEST(CmgTimeOptimalLaw, RejectsNonPositiveParameters) {
  CmgTimeOptimalLawParameters p;
  p.alpha = 0.0;
  EXPECT_THROW(CmgTimeOptimalLaw{p}, std::invalid_argument);
}

}  // namespace
}  // namespace cosim
