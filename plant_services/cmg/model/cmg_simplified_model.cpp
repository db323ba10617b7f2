#include "cmg_simplified_model.hpp"

#include <cmath>

namespace cosim {

// Eq. (21) gives the CMG torques on the platform,
//   T1 = -H (u2 + x7 x10),  T2 = H (u1 - x8 x10),  T3 = I u3 + H (x8 u2 + x7 u1),
// and eq. (20), with the external torques M added to the right-hand sides,
//   I_x x2' = T1 cos x9 - T2 sin x9 + M_x,
//   I_y x4' = T2 cos x9 + T1 sin x9 + M_y,
//   I_z x6' = T3 + M_z.
// Substituting gives eq. (23) line by line below (checked term by term against the OCR text;
// no term had to be re-derived). The disturbance terms are the only addition to eq. (23).
CmgState CmgSimplifiedModel::derivatives(const CmgState& x, const CmgCommand& u,
                                         const CmgDisturbance& d) const {
  const double c9 = std::cos(x.theta3);  // cos x9
  const double s9 = std::sin(x.theta3);  // sin x9
  const double hx = p_.h / p_.ix;        // H / I_x
  const double hy = p_.h / p_.iy;        // H / I_y
  const double hz = p_.h / p_.iz;        // H / I_z

  CmgState dx;
  // eq. (23): x1' = x2
  dx.theta_x = x.theta_x_dot;
  // eq. (23): x2' = -H/I_x [x7 x10 cos x9 - x8 x10 sin x9] - (H/I_x sin x9) u1
  //                 - (H/I_x cos x9) u2;  eq. (20): + M_x / I_x
  dx.theta_x_dot = -hx * (x.theta1 * x.theta3_dot * c9 - x.theta2 * x.theta3_dot * s9) -
                   (hx * s9) * u.u1 - (hx * c9) * u.u2 + d.m_x / p_.ix;
  // eq. (23): x3' = x4
  dx.theta_y = x.theta_y_dot;
  // eq. (23): x4' = -H/I_y [x8 x10 cos x9 + x7 x10 sin x9] + (H/I_y cos x9) u1
  //                 - (H/I_y sin x9) u2;  eq. (20): + M_y / I_y
  dx.theta_y_dot = -hy * (x.theta2 * x.theta3_dot * c9 + x.theta1 * x.theta3_dot * s9) +
                   (hy * c9) * u.u1 - (hy * s9) * u.u2 + d.m_y / p_.iy;
  // eq. (23): x5' = x6
  dx.theta_z = x.theta_z_dot;
  // eq. (23): x6' = H/I_z x7 u1 + H/I_z x8 u2 + I/I_z u3;  eq. (20): + M_z / I_z
  dx.theta_z_dot =
      hz * x.theta1 * u.u1 + hz * x.theta2 * u.u2 + (p_.i_gimbals / p_.iz) * u.u3 + d.m_z / p_.iz;
  // eq. (23): x7' = u1, x8' = u2 (the inner and middle gimbal rates are commanded directly)
  dx.theta1 = u.u1;
  dx.theta2 = u.u2;
  // eq. (23): x9' = x10, x10' = u3 (the outer gimbal is commanded in acceleration)
  dx.theta3 = x.theta3_dot;
  dx.theta3_dot = u.u3;
  return dx;
}

}  // namespace cosim
