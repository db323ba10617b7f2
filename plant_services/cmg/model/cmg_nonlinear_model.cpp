#include "cmg_nonlinear_model.hpp"

#include <cmath>

namespace cosim {

// Eqs. (110)-(112), with theta1 = x7, theta2 = x8, theta1_dot = u1, theta2_dot = u2,
// theta3_dot = x10, theta3_ddot = u3:
//   T1 = -H (u2 cos x7 + x10 sin x7 cos x8)                                          (110)
//   T2 =  H cos x7 (u1 - x10 sin x8)                                                  (111)
//   T3 =  H sin x8 (u2 cos x7 + x10 sin x7 cos x8)
//       + H sin x7 cos x8 (u1 - x10 sin x8) + I u3                                    (112)
//      =  H (sin x7 cos x8 u1 + cos x7 sin x8 u2) + I u3.
// OCR decisions: the second line of (112) is printed "H cos theta2 (sin theta theta_dot +
// sin theta2 theta2_dot) + I theta3_ddot", which is not what the first line expands to; the
// x10 terms of the first line cancel exactly and leave the form used here. It is also what the
// physics gives: the report's T3 is d/dt of the z-component -H cos x7 cos x8 of the rotor
// momentum (rotor along -axis 3 of the inner gimbal in the report's sign convention, see
// eq. 10: "- H w21"), plus I u3. Eq. (111) is printed without its equation number; it is the
// H part of eq. (11) (cos theta1 [... + (theta1_dot - theta3_dot sin theta2) H] - sin theta1
// [...], whose second bracket has no H term). All three reduce to eq. (19) for small
// x7, x8, as the report says.
// T1 is the torque about the inner gimbal axis and T2 about the middle one; eq. (20) takes
// them as the x, y components in the outer gimbal frame, exact for T2 and to first order in x8
// for T1. That is the report's model and is kept: it is what the report calls its original
// equations.
// Eq. (20) with the external torques M added, as in CmgSimplifiedModel:
//   I_x x2' = T1 cos x9 - T2 sin x9 + M_x,  I_y x4' = T2 cos x9 + T1 sin x9 + M_y,
//   I_z x6' = T3 + M_z;  x7' = u1, x8' = u2, x9' = x10, x10' = u3 (eq. 22).
CmgState CmgNonlinearModel::derivatives(const CmgState& x, const CmgCommand& u,
                                        const CmgDisturbance& d) const {
  const double c7 = std::cos(x.theta1);
  const double s7 = std::sin(x.theta1);
  const double c8 = std::cos(x.theta2);
  const double s8 = std::sin(x.theta2);
  const double c9 = std::cos(x.theta3);
  const double s9 = std::sin(x.theta3);

  const double t1 = -p_.h * (u.u2 * c7 + x.theta3_dot * s7 * c8);                    // (110)
  const double t2 = p_.h * c7 * (u.u1 - x.theta3_dot * s8);                          // (111)
  const double t3 = p_.h * (s7 * c8 * u.u1 + c7 * s8 * u.u2) + p_.i_gimbals * u.u3;  // (112)

  CmgState dx;
  dx.theta_x = x.theta_x_dot;
  dx.theta_x_dot = (t1 * c9 - t2 * s9 + d.m_x) / p_.ix;  // eq. (20)
  dx.theta_y = x.theta_y_dot;
  dx.theta_y_dot = (t2 * c9 + t1 * s9 + d.m_y) / p_.iy;  // eq. (20)
  dx.theta_z = x.theta_z_dot;
  dx.theta_z_dot = (t3 + d.m_z) / p_.iz;  // eq. (20)
  dx.theta1 = u.u1;                       // eq. (22)
  dx.theta2 = u.u2;
  dx.theta3 = x.theta3_dot;
  dx.theta3_dot = u.u3;
  return dx;
}

}  // namespace cosim
