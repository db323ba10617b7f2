#include "cmg_gimbal_inertia_model.hpp"

#include <cmath>

namespace cosim {

namespace {

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

Vec3 times(const CmgBodyInertia& i, const Vec3& w) { return {i.i1 * w.x, i.i2 * w.y, i.i3 * w.z}; }

}  // namespace

// Eqs. (7)-(12), re-derived because the OCR of eqs. (9)-(12) is partly unreadable; every term of
// the readable parts of eqs. (10)-(12) was checked against this derivation.
// Frames: 3 = outer gimbal (theta3 about platform z), 2 = middle gimbal (theta2 about axis 2 of
// frame 3, rotation matrix [[c2, 0, s2], [0, 1, 0], [-s2, 0, c2]] of eq. 9), 1 = inner gimbal
// (theta1 about axis 1 of frame 2, [[1, 0, 0], [0, c1, -s1], [0, s1, c1]]). Body rates in
// their own frames (the "{w}_i" after eq. 9; platform rate neglected, w3 = (0, 0, x10)):
//   w2 = (-x10 s2, u2, x10 c2),
//   w1 = (u1 - x10 s2, u2 c1 + x10 s1 c2, -u2 s1 + x10 c1 c2),
// and their derivatives with theta1_ddot = theta2_ddot = 0 (the held commands, see header):
//   w2' = (-u3 s2 - x10 u2 c2, 0, u3 c2 - x10 u2 s2),
//   w1' = (-u3 s2 - x10 u2 c2,
//          -u2 u1 s1 + u3 s1 c2 + x10 (u1 c1 c2 - u2 s1 s2),
//          -u2 u1 c1 + u3 c1 c2 - x10 (u1 s1 c2 + u2 c1 s2)).
// Euler's equations of each body (eq. 7-8 rows: I_1 w1' - (I_2 - I_3) w2 w3 ...), with the
// rotor momentum along -axis 3 of the inner gimbal as the report's "- w21 H", "+ w11 H" of
// eq. (9) imply:
//   tau1 = I1 w1' + w1 x (I1 w1 + (0, 0, -H)),   tau2 = I2 w2' + w2 x (I2 w2),
//   tau3_z = I33 u3 (w3 x I3 w3 = 0 for w3 along a principal axis).
// The axis torques are their projections on the gimbal axes, with the inner body's torque
// carried out through the middle gimbal (eq. 9's rotation products):
//   T1 = tau1_x                                                                        (10)
//   T2 = c1 tau1_y - s1 tau1_z + tau2_y                                                (11)
//   T3 = -s2 (tau1_x + tau2_x) + c2 (s1 tau1_y + c1 tau1_z + tau2_z) + I33 u3          (12)
// Checks: the H terms are exactly eqs. (110)-(112); for small angles with I11 = I21 = I31 and
// I12 = k I22 = k I32 (the report's data, k = 1/4) this gives eqs. (16)-(17) as printed and
// eq. (18) with two OCR/typo decisions: the "+ I32 theta3_ddot" of eq. (18) is I33 theta3_ddot
// (I = I11 + I22 + I33 in eq. 19 needs it), and the middle gimbal's theta3_ddot coefficient is
// I12 s2^2 + I32 c2^2 = I22 (1 - (1 - k) theta2^2), its inertia about z, where eq. (18) prints
// I22 (1 + k theta2^2) (a second-order difference).
// Sign convention: the report applies +T to the platform in eq. (20) (so +I u3 in eq. 19);
// kept, since the laws (eq. 26) are designed on it.
CmgGimbalTorques CmgGimbalInertiaModel::torques(const CmgState& x, const CmgCommand& u) const {
  const double c1 = std::cos(x.theta1);
  const double s1 = std::sin(x.theta1);
  const double c2 = std::cos(x.theta2);
  const double s2 = std::sin(x.theta2);
  const double w3 = x.theta3_dot;
  const double a3 = u.u3;

  const Vec3 w2{-w3 * s2, u.u2, w3 * c2};
  const Vec3 w2_dot{-a3 * s2 - w3 * u.u2 * c2, 0.0, a3 * c2 - w3 * u.u2 * s2};
  const Vec3 w1{u.u1 - w3 * s2, u.u2 * c1 + w3 * s1 * c2, -u.u2 * s1 + w3 * c1 * c2};
  const Vec3 w1_dot{-a3 * s2 - w3 * u.u2 * c2,
                    -u.u2 * u.u1 * s1 + a3 * s1 * c2 + w3 * (u.u1 * c1 * c2 - u.u2 * s1 * s2),
                    -u.u2 * u.u1 * c1 + a3 * c1 * c2 - w3 * (u.u1 * s1 * c2 + u.u2 * c1 * s2)};

  const Vec3 tau1 = times(p_.inner_gimbal, w1_dot) +
                    cross(w1, times(p_.inner_gimbal, w1) + Vec3{0.0, 0.0, -p_.h});
  const Vec3 tau2 = times(p_.middle_gimbal, w2_dot) + cross(w2, times(p_.middle_gimbal, w2));

  CmgGimbalTorques t;
  t.t1 = tau1.x;                              // (10)
  t.t2 = c1 * tau1.y - s1 * tau1.z + tau2.y;  // (11)
  t.t3 = -s2 * (tau1.x + tau2.x) + c2 * (s1 * tau1.y + c1 * tau1.z + tau2.z) +
         p_.outer_gimbal.i3 * a3;  // (12)
  return t;
}

CmgState CmgGimbalInertiaModel::derivatives(const CmgState& x, const CmgCommand& u,
                                            const CmgDisturbance& d) const {
  return platform_derivatives(x, u, d, torques(x, u), p_);
}

}  // namespace cosim
