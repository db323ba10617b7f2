// Unit tests of eq. (23) (+ eq. 20 disturbance torques) at hand-computed states, to 1e-15
// relative. Data: H = 1000 ft-lb-s, I_x = I_y = 40000, I_z = 20000, I = 13 slug-ft^2, so
// H/I_x = H/I_y = 0.025, H/I_z = 0.05, I/I_z = 6.5e-4 (1/slug-ft^2 units folded in).
#include "cmg_simplified_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cmg_state_vector.hpp"

namespace cosim {
namespace {

void expect_rel(double actual, double expected, const char* what) {
  EXPECT_NEAR(actual, expected, 1e-15 * std::abs(expected)) << what;
}

// Common non-trivial state and inputs: x7 = 0.01, x8 = 0.02, x10 = 0.1 rad/s,
// u = (0.05, -0.03, 0.2), M = (25, -10, 4) ft-lb, rates x2 = 1e-3, x4 = -2e-3, x6 = 3e-4.
CmgState base_state(double x9) {
  CmgState x;
  x.theta_x = 1e-4;
  x.theta_x_dot = 1e-3;
  x.theta_y = -2e-4;
  x.theta_y_dot = -2e-3;
  x.theta_z = 5e-5;
  x.theta_z_dot = 3e-4;
  x.theta1 = 0.01;
  x.theta2 = 0.02;
  x.theta3 = x9;
  x.theta3_dot = 0.1;
  return x;
}
const CmgCommand kU{0.05, -0.03, 0.2};
const CmgDisturbance kD{25.0, -10.0, 4.0};

TEST(CmgSimplifiedModel, Eq23AtOuterGimbalAngleZero) {
  const CmgState dx = CmgSimplifiedModel{}.derivatives(base_state(0.0), kU, kD);
  // x1' = x2 = 1e-3, x3' = x4 = -2e-3, x5' = x6 = 3e-4
  expect_rel(dx.theta_x, 1e-3, "x1'");
  expect_rel(dx.theta_y, -2e-3, "x3'");
  expect_rel(dx.theta_z, 3e-4, "x5'");
  // x2' = -0.025 (x7 x10 cos 0 - x8 x10 sin 0) - 0.025 sin0 u1 - 0.025 cos0 u2 + 25/40000
  //     = -0.025 * 0.001 - 0 - 0.025 * (-0.03) + 6.25e-4 = -2.5e-5 + 7.5e-4 + 6.25e-4 = 1.35e-3
  expect_rel(dx.theta_x_dot, 1.35e-3, "x2'");
  // x4' = -0.025 (x8 x10 cos 0 + x7 x10 sin 0) + 0.025 cos0 u1 - 0.025 sin0 u2 - 10/40000
  //     = -0.025 * 0.002 + 0.025 * 0.05 - 0 - 2.5e-4 = -5e-5 + 1.25e-3 - 2.5e-4 = 9.5e-4
  expect_rel(dx.theta_y_dot, 9.5e-4, "x4'");
  // x6' = 0.05 x7 u1 + 0.05 x8 u2 + 6.5e-4 u3 + 4/20000
  //     = 0.05*0.0005 + 0.05*(-0.0006) + 6.5e-4*0.2 + 2e-4 = 2.5e-5 - 3e-5 + 1.3e-4 + 2e-4
  //     = 3.25e-4
  expect_rel(dx.theta_z_dot, 3.25e-4, "x6'");
  // x7' = u1, x8' = u2, x9' = x10, x10' = u3
  expect_rel(dx.theta1, 0.05, "x7'");
  expect_rel(dx.theta2, -0.03, "x8'");
  expect_rel(dx.theta3, 0.1, "x9'");
  expect_rel(dx.theta3_dot, 0.2, "x10'");
}

TEST(CmgSimplifiedModel, Eq23AtOuterGimbalAngleHalfPi) {
  // cos(pi/2) is 6.1e-17 in double, contributing < 1e-19 absolute: below 1e-15 relative.
  const CmgState dx = CmgSimplifiedModel{}.derivatives(base_state(std::numbers::pi / 2.0), kU, kD);
  // x2' = -0.025 (0 - x8 x10) - 0.025 u1 - 0 + 6.25e-4
  //     = 0.025 * 0.002 - 0.025 * 0.05 + 6.25e-4 = 5e-5 - 1.25e-3 + 6.25e-4 = -5.75e-4
  expect_rel(dx.theta_x_dot, -5.75e-4, "x2'");
  // x4' = -0.025 (0 + x7 x10) + 0 - 0.025 u2 - 2.5e-4
  //     = -0.025 * 0.001 + 0.025 * 0.03 - 2.5e-4 = -2.5e-5 + 7.5e-4 - 2.5e-4 = 4.75e-4
  expect_rel(dx.theta_y_dot, 4.75e-4, "x4'");
  // x6' does not depend on x9: 3.25e-4 as above.
  expect_rel(dx.theta_z_dot, 3.25e-4, "x6'");
  expect_rel(dx.theta3, 0.1, "x9'");
}

// x9 = pi/6 (sin = 1/2, cos = sqrt(3)/2), no disturbance, only u2 and the x7 x10 coupling:
// x2' = -0.025 x7 x10 cos x9 - 0.025 cos x9 u2 = -0.025 (sqrt3/2) (0.001 - 0.03)
//     = 0.025 * 0.029 * sqrt3/2 = 7.25e-4 * sqrt3/2
// x4' = -0.025 x7 x10 sin x9 - 0.025 sin x9 u2 = -0.025 * 0.5 * (0.001 - 0.03) = 3.625e-4
TEST(CmgSimplifiedModel, Eq23AtOuterGimbalAngleSixthPi) {
  CmgState x;
  x.theta1 = 0.01;
  x.theta3 = std::numbers::pi / 6.0;
  x.theta3_dot = 0.1;
  const CmgState dx = CmgSimplifiedModel{}.derivatives(x, CmgCommand{0.0, -0.03, 0.0}, {});
  EXPECT_NEAR(dx.theta_x_dot, 7.25e-4 * std::sqrt(3.0) / 2.0, 2e-15 * 7.25e-4);
  EXPECT_NEAR(dx.theta_y_dot, 3.625e-4, 2e-15 * 3.625e-4);
  EXPECT_EQ(dx.theta_z_dot, 0.0);  // x6' = 0.05 (x7 u1 + x8 u2) + ... = 0.05 (0 + 0) = 0
}

// Eq. (20) disturbances alone: I theta'' = M.
TEST(CmgSimplifiedModel, DisturbanceTorquesAloneAccelerateThePlatform) {
  const CmgState dx = CmgSimplifiedModel{}.derivatives({}, {}, CmgDisturbance{25.0, -8.0, 2.0});
  EXPECT_EQ(dx.theta_x_dot, 25.0 / 40000.0);
  EXPECT_EQ(dx.theta_y_dot, -8.0 / 40000.0);
  EXPECT_EQ(dx.theta_z_dot, 2.0 / 20000.0);
  EXPECT_EQ(dx.theta_x, 0.0);  // the rates and gimbal derivatives stay zero
  EXPECT_EQ(dx.theta1, 0.0);
  EXPECT_EQ(dx.theta3_dot, 0.0);
}

TEST(CmgStateVector, RoundTripsInReportOrder) {
  CmgState s;
  s.theta_x = 1;
  s.theta_x_dot = 2;
  s.theta_y = 3;
  s.theta_y_dot = 4;
  s.theta_z = 5;
  s.theta_z_dot = 6;
  s.theta1 = 7;
  s.theta2 = 8;
  s.theta3 = 9;
  s.theta3_dot = 10;
  const CmgStateVector v = to_vector(s);
  for (std::size_t i = 0; i < kCmgStateSize; ++i) EXPECT_EQ(v[i], static_cast<double>(i + 1));
  EXPECT_EQ(to_cmg_state(v), s);
  double raw[kCmgStateSize];
  store(s, raw);
  EXPECT_EQ(to_cmg_state(raw), s);
}

}  // namespace
}  // namespace cosim
