#pragma once
// The SDK's worked example (docs/extending.md): a PD law for the CMG platform of NASA CR-66904.
// It asks each axis for the acceleration of a damped oscillator, x2' = -kp x1 - kd x2 (and the
// same for x3, x4), and gets it from the gimbals through the report's own inversion: the
// coupling terms eps of eq. (27) are cancelled and the rest is commanded by eqs. (40), (41) with
// sigma = (kp x + kd x' - eps) / alpha_bar, bounded to [-1, 1] (|W| <= alpha_bar, eq. 37); u3
// from eq. (26) keeps x6' = 0. A plain class: no DDS, testable alone.
#include <algorithm>
#include <cmath>

#include "cmg_gimbal_command.hpp"

namespace cosim {

struct CmgPdLawParameters {
  double kp = 0.04;                         // 1/s^2: natural frequency 0.2 rad/s
  double kd = 0.4;                          // 1/s: damping ratio 1 (critically damped)
  double alpha = 3.141592653589793 / 36.0;  // gimbal-rate bound, rad/s (5 deg/s, section IV-D)
  double h = 1000.0, ix = 40000.0, iy = 40000.0, i_gimbals = 13.0;  // section IV-C
};

class CmgPdLaw {
 public:
  explicit CmgPdLaw(CmgPdLawParameters p) : p_(p) {}
  CmgCommand operator()(const CmgMeasurement& m) const { return (*this)(to_state(m)); }
  CmgCommand operator()(const CmgState& x) const {
    const double c9 = std::cos(x.theta3), s9 = std::sin(x.theta3);
    const CmgCoupling eps = coupling_accelerations(x, c9, s9, p_.h, p_.ix, p_.iy);
    // eq. (23) with eqs. (40), (41): x2' = -eps1 - alpha_bar_x sigma1, x4' = -eps2 -
    // alpha_bar_y sigma2, where alpha_bar = alpha H / I.
    const double sigma1 =
        bounded((p_.kp * x.theta_x + p_.kd * x.theta_x_dot - eps.eps1) / (p_.alpha * p_.h / p_.ix));
    const double sigma2 =
        bounded((p_.kp * x.theta_y + p_.kd * x.theta_y_dot - eps.eps2) / (p_.alpha * p_.h / p_.iy));
    return gimbal_command(x, c9, s9, sigma1, sigma2, p_.alpha, p_.h, p_.i_gimbals);
  }

 private:
  static double bounded(double sigma) { return std::clamp(sigma, -1.0, 1.0); }
  CmgPdLawParameters p_;
};

}  // namespace cosim
