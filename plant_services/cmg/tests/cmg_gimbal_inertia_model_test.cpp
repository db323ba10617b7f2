// Unit tests of CmgGimbalInertiaModel (eqs. 10-12 / 16-18 with eq. 20): reduction to the
// nonlinear model without gimbal inertias, agreement with the printed small-angle eqs. (16)-(18),
// and the z angular momentum balance over a held step.
#include "cmg_gimbal_inertia_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cmg_nonlinear_model.hpp"
#include "cmg_plant_stepper.hpp"
#include "cmg_state_vector.hpp"

namespace cosim {
namespace {

CmgState large_angle_state() {
  CmgState x;
  x.theta_x_dot = 2e-4;
  x.theta1 = 0.6;
  x.theta2 = -0.45;
  x.theta3 = 1.1;
  x.theta3_dot = 0.25;
  return x;
}

// With I1 = I2 = I3 = 0 only the rotor terms are left: eqs. (10)-(12) become eqs. (110)-(112)
// without their I theta3_ddot term, i.e. CmgNonlinearModel with i_gimbals = 0. Checked at
// large gimbal angles (where the trigonometry matters) to 1e-13 relative (the two compute
// T3 in different orders).
TEST(CmgGimbalInertiaModel, ZeroGimbalInertiasReduceToNonlinearModel) {
  CmgParameters p;
  p.inner_gimbal = {};
  p.middle_gimbal = {};
  p.outer_gimbal = {};
  p.i_gimbals = 0.0;
  const CmgGimbalInertiaModel gimbal(p);
  const CmgNonlinearModel nonlinear(p);
  const CmgCommand u{0.07, -0.05, 0.15};
  const CmgDisturbance d{25.0, 1.0, -3.0};
  for (double scale : {1.0, -0.5, 2.0}) {
    CmgState x = large_angle_state();
    x.theta1 *= scale;
    x.theta2 *= scale;
    const CmgStateVector a = to_vector(gimbal.derivatives(x, u, d));
    const CmgStateVector b = to_vector(nonlinear.derivatives(x, u, d));
    for (std::size_t i = 0; i < kCmgStateSize; ++i) {
      EXPECT_NEAR(a[i], b[i], 1e-13 * std::max(std::abs(b[i]), 1e-6)) << "x" << i + 1;
    }
  }
}

// Eqs. (16)-(18) as printed, for the report's inertias (I11 = I21 = I31 = 1, I12 = k I22 =
// k I32 with I22 = 4, k = 1/4, I33 = 8) and theta1_ddot = theta2_ddot = 0, with H = 0 so that
// only the gimbal-inertia couples are compared (the rotor terms are checked against
// eqs. 110-112 above). Eq. (18) is read with I33 theta3_ddot for the printed I32 theta3_ddot
// (see cmg_gimbal_inertia_model.cpp). At gimbal angles 1e-3 rad the neglected terms are of
// order I angle^2 (u3, x10^2) <= 1e-6 ft-lb, and the compared couples are up to 1e-2 ft-lb
// (I11 x10 u1) and 1.6 ft-lb (I u3); tolerance 2e-6 ft-lb absolute.
TEST(CmgGimbalInertiaModel, Eqs16To18_SmallAngleFormMatchesPrintedEquations) {
  CmgParameters p;
  p.h = 0.0;
  const CmgGimbalInertiaModel m(p);
  const double i11 = 1.0, i22 = 4.0, i33 = 8.0, k = 0.25;
  const CmgCommand u{0.05, -0.03, 0.12};
  for (double s1 : {1.0, -1.0}) {
    for (double s2 : {1.0, -1.0}) {
      CmgState x;
      x.theta1 = s1 * 1e-3;
      x.theta2 = s2 * 0.8e-3;
      x.theta3 = 0.4;
      x.theta3_dot = 0.2;
      const double t1 = x.theta1, t2 = x.theta2, w3 = x.theta3_dot;
      const double a1 = u.u1, a2 = u.u2, a3 = u.u3;  // theta1_dot, theta2_dot, theta3_ddot
      // (16): T1 = I11 (theta1_ddot - theta3_ddot theta2 - theta3_dot theta2_dot)
      const double e16 = i11 * (-a3 * t2 - w3 * a2);
      // (17): T2 = I11 {theta2_ddot (1 + theta1^2) + theta3_dot theta1_dot (1 + theta1^2)
      //                 - theta3_dot^2 theta2} + I22 (theta2_ddot + theta3_dot^2 theta2)
      const double e17 = i11 * (w3 * a1 * (1.0 + t1 * t1) - w3 * w3 * t2) + i22 * (w3 * w3 * t2);
      // (18): T3 = -I11 {theta1_ddot theta2 - theta3_ddot (1 + theta1^2 + theta2^2)
      //                  + theta1_dot theta2_dot (1 + theta1^2) + theta2_dot theta3_dot
      //                  theta1^2 theta2}
      //            + I22 {theta3_ddot (1 + k theta2^2) - 2 (1 - k) theta2_dot theta3_dot theta2}
      //            + I33 theta3_ddot
      const double e18 = -i11 * (-a3 * (1.0 + t1 * t1 + t2 * t2) + a1 * a2 * (1.0 + t1 * t1) +
                                 a2 * w3 * t1 * t1 * t2) +
                         i22 * (a3 * (1.0 + k * t2 * t2) - 2.0 * (1.0 - k) * a2 * w3 * t2) +
                         i33 * a3;
      const CmgGimbalTorques t = m.torques(x, u);
      EXPECT_NEAR(t.t1, e16, 2e-6);
      EXPECT_NEAR(t.t2, e17, 2e-6);
      EXPECT_NEAR(t.t3, e18, 2e-6);
    }
  }
}

// Angular momentum of the gimbal assembly about the outer gimbal axis (platform z), computed
// from the body momenta, independently of the Euler-equation torques in the model:
//   L_z = e_z . [R2 (R1 (I1 w1 + (0, 0, -H)) + I2 w2) + I3 w3]
// (rotor along -axis 3 of the inner gimbal, the report's sign). Eq. (12) is T3 = dL_z/dt with
// the commands held, and eq. (20) I_z x6' = T3, so I_z x6 - L_z is conserved over each held
// step when M_z = 0 (not across steps: the impulses at command jumps are not modelled).
double assembly_momentum_z(const CmgParameters& p, const CmgState& x, const CmgCommand& u) {
  const double c1 = std::cos(x.theta1), s1 = std::sin(x.theta1);
  const double c2 = std::cos(x.theta2), s2 = std::sin(x.theta2);
  const double w3 = x.theta3_dot;
  // Body 1 momentum in frame 1, then in frame 2 (R1 = [[1,0,0],[0,c1,-s1],[0,s1,c1]]).
  const double w1x = u.u1 - w3 * s2, w1y = u.u2 * c1 + w3 * s1 * c2,
               w1z = -u.u2 * s1 + w3 * c1 * c2;
  const double l1x = p.inner_gimbal.i1 * w1x;
  const double l1y = p.inner_gimbal.i2 * w1y;
  const double l1z = p.inner_gimbal.i3 * w1z - p.h;
  const double l12x = l1x;
  const double l12z = s1 * l1y + c1 * l1z;
  // Body 2 momentum in frame 2.
  const double l2x = p.middle_gimbal.i1 * (-w3 * s2);
  const double l2z = p.middle_gimbal.i3 * (w3 * c2);
  // Into frame 3 (R2 = [[c2,0,s2],[0,1,0],[-s2,0,c2]]), z row; plus body 3.
  return -s2 * (l12x + l2x) + c2 * (l12z + l2z) + p.outer_gimbal.i3 * w3;
}

TEST(CmgGimbalInertiaModel, Eq12_ZMomentumConservedOverEachHeldStep) {
  const CmgParameters p;
  CmgPlantStepper stepper("gimbal_inertia", p);
  CmgState x = large_angle_state();
  for (int k = 0; k < 20; ++k) {
    const CmgCommand u{0.08 * std::sin(0.7 * k), -0.08 * std::cos(0.4 * k), 0.17 * std::sin(k)};
    const double before = p.iz * x.theta_z_dot - assembly_momentum_z(p, x, u);
    x = stepper.step(x, u, CmgDisturbance{25.0, -5.0, 0.0}, 0.05 * k, 0.05);
    const double after = p.iz * x.theta_z_dot - assembly_momentum_z(p, x, u);
    EXPECT_NEAR(after, before, 1e-9 * p.h) << "step " << k;
  }
}

// With the report's inertias the gimbal couples are small next to the rotor terms
// (I11 / H = 1e-3, the argument of eq. 19): at a typical closed-loop state the x-, y-axis
// accelerations differ from the nonlinear model's by at most a few 1e-3 relative.
TEST(CmgGimbalInertiaModel, ReportInertiasAreSmallCorrectionsToNonlinearModel) {
  const CmgParameters p;
  CmgState x;
  x.theta1 = 0.02;
  x.theta2 = -0.03;
  x.theta3 = 0.3;
  x.theta3_dot = 0.05;
  const CmgCommand u{0.087, -0.087, 0.17};
  const CmgState a = CmgGimbalInertiaModel(p).derivatives(x, u, CmgDisturbance{});
  const CmgState b = CmgNonlinearModel(p).derivatives(x, u, CmgDisturbance{});
  EXPECT_NE(a.theta_x_dot, b.theta_x_dot);
  EXPECT_NEAR(a.theta_x_dot, b.theta_x_dot, 5e-3 * std::abs(b.theta_x_dot));
  EXPECT_NEAR(a.theta_y_dot, b.theta_y_dot, 5e-3 * std::abs(b.theta_y_dot));
  EXPECT_NEAR(a.theta_z_dot, b.theta_z_dot, 5e-2 * std::abs(b.theta_z_dot));
}

}  // namespace
}  // namespace cosim
