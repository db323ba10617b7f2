#include "cmg_time_optimal_law.hpp"

#include <cmath>
#include <stdexcept>

#include "cmg_gimbal_command.hpp"

namespace cosim {

namespace {

// sgn with sgn(0) = 0: at the origin (or exactly on a switching curve) the law commands zero.
double sgn(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }

// The sign of the switching function of eq. (38) (eq. 39 with x3, x4, eps2):
//   sgn[ p + v |v| / D ],  D = 2 (alpha_bar - eps sgn p)  (kDerived)
//                          D = 2 alpha_bar - eps sgn p     (kAsPrinted).
// Sign convention, checked against eq. (28) p'' = -(eps + W): for p > 0 at rest the switching
// function is > 0, so W = +alpha_bar and p'' = -alpha_bar - eps < 0: the law drives p toward
// 0. On the curve's p > 0 branch (v < 0, final arc W = -alpha_bar, p'' = alpha_bar - eps > 0)
// the backward trajectory from the origin is p = v^2 / (2 (alpha_bar - eps)), which is where
// the derived denominator vanishes the switching function.
// If D <= 0 the coupling eps exceeds the control authority and the curve does not exist; the
// limit of the switching function for D -> 0+ is sgn(v) (sgn(p) when v = 0), used then.
double switching_sign(double p, double v, double eps, double alpha_bar, SwitchingDenominator form) {
  const double d = form == SwitchingDenominator::kDerived ? 2.0 * (alpha_bar - eps * sgn(p))
                                                          : 2.0 * alpha_bar - eps * sgn(p);
  if (!(d > 0.0)) return v != 0.0 ? sgn(v) : sgn(p);
  return sgn(p + v * std::abs(v) / d);
}

}  // namespace

CmgTimeOptimalLaw::CmgTimeOptimalLaw(CmgTimeOptimalLawParameters p) : p_(p) {
  if (!(p_.h > 0.0) || !(p_.ix > 0.0) || !(p_.iy > 0.0) || !(p_.i_gimbals > 0.0) ||
      !(p_.alpha > 0.0)) {
    throw std::invalid_argument("CmgTimeOptimalLaw: H, I_x, I_y, I and alpha must all be > 0");
  }
}

CmgCommand CmgTimeOptimalLaw::compute(const CmgMeasurement& x) const {
  return compute(to_state(x));
}

CmgCommand CmgTimeOptimalLaw::compute(const CmgState& x) const {
  const double c9 = std::cos(x.theta3);                                         // cos x9
  const double s9 = std::sin(x.theta3);                                         // sin x9
  const CmgCoupling e = coupling_accelerations(x, c9, s9, p_.h, p_.ix, p_.iy);  // eq. (27)
  // eqs. (38), (39): W* = alpha_bar sgn[...]; only the signs sigma are needed.
  const double sigma1 =
      switching_sign(x.theta_x, x.theta_x_dot, e.eps1, alpha_bar_x(), p_.denominator);
  const double sigma2 =
      switching_sign(x.theta_y, x.theta_y_dot, e.eps2, alpha_bar_y(), p_.denominator);
  return gimbal_command(x, c9, s9, sigma1, sigma2, p_.alpha, p_.h,
                        p_.i_gimbals);  // (40)-(41), (26)
}

}  // namespace cosim
