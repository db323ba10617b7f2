#pragma once
// The two pieces every x/y law of NASA CR-66904 section IV shares, whatever decides the signs
// of the per-axis torques W1, W2 (the time-optimal switching curves of eqs. 38-39, or the time +
// energy dead zone of section IV-E): the coupling terms of eq. (27), and the gimbal command of
// eqs. (40), (41) with u3 of eq. (26). Units: rad, rad/s, ft-lb-s, slug-ft^2.
#include "cosim/types/cmg_types.hpp"

namespace cosim {

// eq. (27): the coupling accelerations due to the outer gimbal rate x10, frozen while the
// controls are chosen (section IV-C):
//   eps1 = x10 [x7 cos x9 - x8 sin x9] H / I_x,  eps2 = x10 [x8 cos x9 + x7 sin x9] H / I_y.
struct CmgCoupling {
  double eps1 = 0.0;
  double eps2 = 0.0;
};

inline CmgCoupling coupling_accelerations(const CmgState& x, double c9, double s9, double h,
                                          double ix, double iy) {
  return {x.theta3_dot * (x.theta1 * c9 - x.theta2 * s9) * h / ix,
          x.theta3_dot * (x.theta2 * c9 + x.theta1 * s9) * h / iy};
}

// W1 = alpha_bar sigma1, W2 = alpha_bar sigma2 with sigma in {-1, 0, 1}:
//   eq. (40): u1 = alpha sin x9 sigma1 - alpha cos x9 sigma2
//   eq. (41): u2 = alpha sin x9 sigma2 + alpha cos x9 sigma1
// (these invert eq. 27: W1 = (u1 sin x9 + u2 cos x9) H/I_x, W2 = (-u1 cos x9 + u2 sin x9) H/I_y),
//   eq. (26): u3 = -(H / I) (x7 u1 + x8 u2), which makes x6' = 0 in eq. (23).
inline CmgCommand gimbal_command(const CmgState& x, double c9, double s9, double sigma1,
                                 double sigma2, double alpha, double h, double i_gimbals) {
  CmgCommand u;
  u.u1 = alpha * s9 * sigma1 - alpha * c9 * sigma2;
  u.u2 = alpha * s9 * sigma2 + alpha * c9 * sigma1;
  u.u3 = -(h / i_gimbals) * (x.theta1 * u.u1 + x.theta2 * u.u2);
  return u;
}

}  // namespace cosim
