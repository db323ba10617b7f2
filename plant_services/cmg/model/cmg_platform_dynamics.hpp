#pragma once
// The platform of eq. (20) and the gimbal kinematics of eq. (22), driven by the control-element
// torques T1, T2, T3: shared by every CMG model that computes those torques itself (the
// nonlinear model of eqs. 110-112 and the gimbal-inertia model of eqs. 16-18).
// Units: ft-lb, slug-ft^2, rad, s.
#include <cmath>

#include "cmg_parameters.hpp"
#include "cosim/types/cmg_types.hpp"

namespace cosim {

// The torques about the inner, middle and outer gimbal axes, T1, T2, T3 of eqs. (10)-(12), ft-lb.
struct CmgGimbalTorques {
  double t1 = 0.0;
  double t2 = 0.0;
  double t3 = 0.0;
};

// Eq. (20) with the external torques M added:
//   I_x x2' = T1 cos x9 - T2 sin x9 + M_x,  I_y x4' = T2 cos x9 + T1 sin x9 + M_y,
//   I_z x6' = T3 + M_z;  x7' = u1, x8' = u2, x9' = x10, x10' = u3 (eq. 22).
inline CmgState platform_derivatives(const CmgState& x, const CmgCommand& u,
                                     const CmgDisturbance& d, const CmgGimbalTorques& t,
                                     const CmgParameters& p) {
  const double c9 = std::cos(x.theta3);
  const double s9 = std::sin(x.theta3);
  CmgState dx;
  dx.theta_x = x.theta_x_dot;
  dx.theta_x_dot = (t.t1 * c9 - t.t2 * s9 + d.m_x) / p.ix;  // eq. (20)
  dx.theta_y = x.theta_y_dot;
  dx.theta_y_dot = (t.t2 * c9 + t.t1 * s9 + d.m_y) / p.iy;  // eq. (20)
  dx.theta_z = x.theta_z_dot;
  dx.theta_z_dot = (t.t3 + d.m_z) / p.iz;  // eq. (20)
  dx.theta1 = u.u1;                        // eq. (22)
  dx.theta2 = u.u2;
  dx.theta3 = x.theta3_dot;
  dx.theta3_dot = u.u3;
  return dx;
}

}  // namespace cosim
