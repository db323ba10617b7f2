// Unit tests of CmgNonlinearModel (eqs. 110-112 with eq. 20): the small-angle limit eq. (23),
// hand-checked derivatives, and the z-axis invariant of the model.
#include "cmg_nonlinear_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cmg_plant_stepper.hpp"
#include "cmg_simplified_model.hpp"
#include "cmg_state_vector.hpp"

namespace cosim {
namespace {

// Largest |a_i - b_i| / max|b|: relative difference of two derivative vectors.
double relative_difference(const CmgState& a, const CmgState& b) {
  const CmgStateVector va = to_vector(a);
  const CmgStateVector vb = to_vector(b);
  double diff = 0.0;
  double scale = 0.0;
  for (std::size_t i = 0; i < kCmgStateSize; ++i) {
    diff = std::max(diff, std::abs(va[i] - vb[i]));
    scale = std::max(scale, std::abs(vb[i]));
  }
  return diff / scale;
}

// Eqs. (110)-(112) reduce to eq. (19), hence eq. (23), for small x7, x8 (the report: "these
// clearly reduce to the latter when theta1 and theta2 are small"). The differences are
// cos - 1 = O(angle^2) factors, so with gimbal angles 1e-4 rad the relative difference of the
// derivatives must be O(angle^2) = 1e-8, well within O(angle). x9 is not small-angle in either
// model (0.7 rad here).
TEST(CmgNonlinearModel, Eq23_SmallGimbalAnglesReduceToSimplifiedModel) {
  const double angle = 1e-4;
  const CmgCommand u{0.05, -0.03, 0.12};
  const CmgDisturbance d{25.0, -3.0, 2.0};
  const CmgNonlinearModel nonlinear;
  const CmgSimplifiedModel simplified;
  for (double sign7 : {1.0, -1.0}) {
    for (double sign8 : {1.0, -1.0}) {
      CmgState x;
      x.theta1 = sign7 * angle;
      x.theta2 = sign8 * 0.7 * angle;
      x.theta3 = 0.7;
      x.theta3_dot = 0.2;
      x.theta_x_dot = 1e-4;
      const double rel =
          relative_difference(nonlinear.derivatives(x, u, d), simplified.derivatives(x, u, d));
      EXPECT_LE(rel, angle);
      EXPECT_LE(rel, 10.0 * angle * angle);
    }
  }
}

// Hand-checked states (H = 1000, I_x = I_y = 40000, I_z = 20000, I = 13).
// (a) x7 = pi/2, x8 = pi/3, x9 = 0: cos x7 = 0, cos x8 = 1/2, so T1 = -H x10 / 2, T2 = 0,
//     T3 = H u1 / 2 + I u3 (eq. 112: sin x7 cos x8 u1).
// (b) x7 = 0, x8 = pi/2, x9 = pi/2: T1 = -H u2, T2 = H (u1 - x10), T3 = H u2 + I u3, and
//     eq. (20) with cos x9 = 0, sin x9 = 1: x2' = -T2 / I_x, x4' = T1 / I_y.
TEST(CmgNonlinearModel, Eqs110To112_HandCheckedStates) {
  const CmgNonlinearModel m;
  const CmgCommand u{0.05, -0.03, 0.1};
  {
    CmgState x;
    x.theta1 = std::numbers::pi / 2.0;
    x.theta2 = std::numbers::pi / 3.0;
    x.theta3_dot = 0.02;
    const CmgState dx = m.derivatives(x, u, CmgDisturbance{});
    EXPECT_NEAR(dx.theta_x_dot, -1000.0 * 0.02 / 2.0 / 40000.0, 1e-15);  // -2.5e-4
    EXPECT_NEAR(dx.theta_y_dot, 0.0, 1e-15);
    EXPECT_NEAR(dx.theta_z_dot, (1000.0 * 0.05 / 2.0 + 13.0 * 0.1) / 20000.0, 1e-15);
  }
  {
    CmgState x;
    x.theta2 = std::numbers::pi / 2.0;
    x.theta3 = std::numbers::pi / 2.0;
    x.theta3_dot = 0.02;
    const CmgState dx = m.derivatives(x, u, CmgDisturbance{4.0, 8.0, -2.0});
    EXPECT_NEAR(dx.theta_x_dot, (-1000.0 * (0.05 - 0.02) + 4.0) / 40000.0, 1e-15);
    EXPECT_NEAR(dx.theta_y_dot, (1000.0 * 0.03 + 8.0) / 40000.0, 1e-15);
    EXPECT_NEAR(dx.theta_z_dot, (1000.0 * -0.03 + 13.0 * 0.1 - 2.0) / 20000.0, 1e-15);
    EXPECT_EQ(dx.theta1, u.u1);
    EXPECT_EQ(dx.theta2, u.u2);
    EXPECT_EQ(dx.theta3, x.theta3_dot);
    EXPECT_EQ(dx.theta3_dot, u.u3);
  }
}

// The z-axis balance of the model: eq. (112) is T3 = d/dt(-H cos x7 cos x8 + I x10), so with
// M_z = 0 eq. (20) conserves C = I_z x6 + H cos x7 cos x8 - I x10 (the z angular momentum of
// platform + CMG in the report's sign convention, where the platform receives +T; see
// cmg_nonlinear_model.cpp). Unlike eq. (23)'s -H (x7^2 + x8^2)/2 form, this holds for any
// gimbal angle. Integrated with the stepper over 200 held steps with varying commands and large
// gimbal angles; tolerance 1e-9 of H (CVODE rtol 1e-10).
TEST(CmgNonlinearModel, Eq112_ZMomentumConservedWithoutExternalTorque) {
  const CmgParameters p;
  CmgPlantStepper stepper("nonlinear", p);
  auto invariant = [&p](const CmgState& x) {
    return p.iz * x.theta_z_dot + p.h * std::cos(x.theta1) * std::cos(x.theta2) -
           p.i_gimbals * x.theta3_dot;
  };
  CmgState x;
  x.theta1 = 0.4;
  x.theta2 = -0.3;
  x.theta3_dot = 0.1;
  const double c0 = invariant(x);
  for (int k = 0; k < 200; ++k) {
    const CmgCommand u{0.08 * std::sin(0.1 * k), -0.08 * std::cos(0.07 * k),
                       0.17 * std::sin(0.3 * k)};
    x = stepper.step(x, u, CmgDisturbance{25.0, -5.0, 0.0}, 0.01 * k, 0.01);
  }
  EXPECT_GT(std::abs(x.theta1 - 0.4), 1e-3);  // the gimbals did move
  EXPECT_NEAR(invariant(x), c0, 1e-9 * p.h);
}

}  // namespace
}  // namespace cosim
