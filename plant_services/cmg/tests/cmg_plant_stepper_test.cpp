// Unit tests of CmgPlantStepper: one held-input step against closed-form solutions of eq. (23).
#include "cmg_plant_stepper.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <utility>

namespace cosim {
namespace {

// With x9 = x10 = u3 = 0 held, eq. (23) is polynomial in t: x7 = x7(0) + u1 t,
// x8 = x8(0) + u2 t, x2' = -0.025 u2 + M_x/I_x (constant), x4' = 0.025 u1 + M_y/I_y,
// x6' = 0.05 (x7 u1 + x8 u2) + M_z/I_z (linear in t). Tolerance 1e-12 absolute (CVODE
// rtol 1e-10 on states of order 1e-2..1e-4).
TEST(CmgPlantStepper, HeldInputStepMatchesClosedForm) {
  CmgPlantStepper stepper;
  CmgState x0;
  x0.theta1 = 0.01;
  x0.theta2 = -0.02;
  const CmgCommand u{0.05, -0.03, 0.0};
  const CmgDisturbance d{25.0, -10.0, 4.0};
  const double h = 0.2;
  const CmgState x = stepper.step(x0, u, d, 1.0, h);

  const double ax = -0.025 * u.u2 + 25.0 / 40000.0;
  const double ay = 0.025 * u.u1 - 10.0 / 40000.0;
  // x6' = 0.05 [(x7(0) u1 + x8(0) u2) + (u1^2 + u2^2) t] + 2e-4
  const double c0 = 0.05 * (x0.theta1 * u.u1 + x0.theta2 * u.u2) + 4.0 / 20000.0;
  const double c1 = 0.05 * (u.u1 * u.u1 + u.u2 * u.u2);
  EXPECT_NEAR(x.theta_x, 0.5 * ax * h * h, 1e-12);
  EXPECT_NEAR(x.theta_x_dot, ax * h, 1e-12);
  EXPECT_NEAR(x.theta_y, 0.5 * ay * h * h, 1e-12);
  EXPECT_NEAR(x.theta_y_dot, ay * h, 1e-12);
  EXPECT_NEAR(x.theta_z_dot, c0 * h + 0.5 * c1 * h * h, 1e-12);
  EXPECT_NEAR(x.theta_z, 0.5 * c0 * h * h + c1 * h * h * h / 6.0, 1e-12);
  EXPECT_NEAR(x.theta1, 0.01 + u.u1 * h, 1e-12);
  EXPECT_NEAR(x.theta2, -0.02 + u.u2 * h, 1e-12);
  EXPECT_EQ(x.theta3, 0.0);
  EXPECT_EQ(x.theta3_dot, 0.0);
  EXPECT_GT(stepper.statistics().steps, 0);
}

// The outer gimbal: x10 = u3 t, x9 = u3 t^2 / 2 exactly (held u3).
TEST(CmgPlantStepper, OuterGimbalIntegratesHeldAcceleration) {
  CmgPlantStepper stepper;
  const CmgState x = stepper.step({}, CmgCommand{0.0, 0.0, 0.3}, {}, 0.0, 0.5);
  EXPECT_NEAR(x.theta3_dot, 0.15, 1e-12);
  EXPECT_NEAR(x.theta3, 0.0375, 1e-12);
  EXPECT_NEAR(x.theta_z_dot, 6.5e-4 * 0.15, 1e-14);  // I/I_z u3 t
}

TEST(CmgPlantStepper, ZeroStepReturnsStateAndNegativeStepThrows) {
  CmgPlantStepper stepper;
  CmgState x0;
  x0.theta_x = 1e-4;
  EXPECT_EQ(stepper.step(x0, {}, {}, 0.0, 0.0), x0);
  EXPECT_THROW(stepper.step(x0, {}, {}, 0.0, -1e-3), std::invalid_argument);
}

// The stepper may be moved (the service may hold it by value); results stay bit-identical.
TEST(CmgPlantStepper, MovedStepperIsBitIdentical) {
  CmgState x0;
  x0.theta_x = 7.5e-4;
  x0.theta1 = 0.01;
  x0.theta3_dot = 0.05;
  const CmgCommand u{0.02, 0.08, -0.1};
  CmgPlantStepper a;
  const CmgState xa = a.step(x0, u, {}, 0.0, 1e-3);
  CmgPlantStepper b = std::move(a);
  const CmgState xb = b.step(x0, u, {}, 0.0, 1e-3);
  EXPECT_EQ(std::memcmp(&xa, &xb, sizeof(CmgState)), 0);
}

}  // namespace
}  // namespace cosim
