#pragma once
// Closed-form minimum time of the outer-gimbal z-axis problem of NASA CR-66904 section IV-C:
//   x5' = x6,  x6' = (I / I_z) u3,  |u3| <= beta   (eq. 23 with u1 = u2 = 0),
// i.e. a double integrator with acceleration bound delta = I beta / I_z (rad/s^2).
//
// Units: a in rad, b in rad/s, delta in rad/s^2, the result in s.

namespace cosim {

// delta = I beta / I_z, the z-axis acceleration bound (section IV-C: 13 * 0.1745 / 20000 =
// 1.134e-4 rad/s^2). Throws std::invalid_argument unless i_gimbals, beta and iz are > 0.
double outer_gimbal_delta(double i_gimbals, double beta, double iz);

// Minimum time from (x5, x6) = (a, b) to the origin with |x6'| <= delta:
//   a + b|b|/(2 delta) > 0:  t_f = ( b + sqrt(2 (b^2 + 2 a delta))) / delta   (the report's)
//   a + b|b|/(2 delta) < 0:  t_f = (-b + sqrt(2 (b^2 - 2 a delta))) / delta   (its mirror)
//   a + b|b|/(2 delta) = 0:  t_f = |b| / delta                                (on the curve)
// Derivation (the report's "tedious calculation"): above the switching curve the first arc is
// x6' = -delta down to x6 = -V, then x6' = +delta up to 0 on the curve x5 = x6^2/(2 delta).
// Energy along the first arc gives V^2 = a delta + b^2/2, so t_f = (b + V)/delta + V/delta =
// (b + 2V)/delta = (b + sqrt(2 (b^2 + 2 a delta)))/delta. The mirror case is (a, b) -> (-a, -b).
// The report's example (a, b) = (0, 1.2e-3 rad/s): (1 + sqrt 2) b / delta = 25.54 s.
// Throws std::invalid_argument unless delta > 0.
double outer_gimbal_min_time(double a, double b, double delta);

}  // namespace cosim
