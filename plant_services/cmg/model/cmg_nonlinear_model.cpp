#include "cmg_nonlinear_model.hpp"

#include <cmath>

#include "cmg_platform_dynamics.hpp"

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
// Then eq. (20) with the external torques added and eq. (22): platform_derivatives().
CmgState CmgNonlinearModel::derivatives(const CmgState& x, const CmgCommand& u,
                                        const CmgDisturbance& d) const {
  const double c7 = std::cos(x.theta1);
  const double s7 = std::sin(x.theta1);
  const double c8 = std::cos(x.theta2);
  const double s8 = std::sin(x.theta2);

  CmgGimbalTorques t;
  t.t1 = -p_.h * (u.u2 * c7 + x.theta3_dot * s7 * c8);                    // (110)
  t.t2 = p_.h * c7 * (u.u1 - x.theta3_dot * s8);                          // (111)
  t.t3 = p_.h * (s7 * c8 * u.u1 + c7 * s8 * u.u2) + p_.i_gimbals * u.u3;  // (112)
  return platform_derivatives(x, u, d, t, p_);                            // eqs. (20), (22)
}

}  // namespace cosim
