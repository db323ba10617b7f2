#include "cmg_time_energy_law.hpp"

#include <cmath>
#include <stdexcept>

namespace cosim {

namespace {

double sgn(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }

// The bang-off-bang sign of one axis (see the header). The time-optimal part repeats
// CmgTimeOptimalLaw's switching_sign (eq. 38 and its two denominator readings, including the
// D <= 0 limit) so that k_bar = 0 gives the same commands bit for bit.
double dead_zone_sign(double p, double v, double eps, double alpha_bar, double factor,
                      SwitchingDenominator form) {
  const double d = form == SwitchingDenominator::kDerived ? 2.0 * (alpha_bar - eps * sgn(p))
                                                          : 2.0 * alpha_bar - eps * sgn(p);
  // No switching curve when the coupling exceeds the authority: drive as the time-optimal law.
  if (!(d > 0.0)) return v != 0.0 ? sgn(v) : sgn(p);
  const double vv = v * std::abs(v);
  const double s0 = sgn(p + vv / d);           // gamma_0: the time-optimal curve, eq. (38)
  const double sk = sgn(p + factor * vv / d);  // gamma_k: the coast-start curve
  return s0 == sk ? s0 : 0.0;                  // between them: the dead band, control off
}

}  // namespace

CmgTimeEnergyLaw::CmgTimeEnergyLaw(CmgTimeEnergyLawParameters p) : p_(p) {
  CmgTimeOptimalLaw validate(p_.base);  // throws on invalid H, I_x, I_y, I, alpha
  (void)validate;
  if (!(p_.k_bar >= 0.0)) throw std::invalid_argument("CmgTimeEnergyLaw: k_bar must be >= 0");
}

double CmgTimeEnergyLaw::kappa() const noexcept {
  return 2.0 * p_.k_bar * p_.base.h * p_.base.alpha * p_.base.alpha;
}

CmgCommand CmgTimeEnergyLaw::compute(const CmgMeasurement& x) const { return compute(to_state(x)); }

CmgCommand CmgTimeEnergyLaw::compute(const CmgState& x) const {
  const CmgTimeOptimalLawParameters& b = p_.base;
  const double c9 = std::cos(x.theta3);
  const double s9 = std::sin(x.theta3);
  // eq. (27): the coupling accelerations, frozen while choosing the controls (section IV-C).
  const double eps1 = x.theta3_dot * (x.theta1 * c9 - x.theta2 * s9) * b.h / b.ix;
  const double eps2 = x.theta3_dot * (x.theta2 * c9 + x.theta1 * s9) * b.h / b.iy;
  const double f = dead_zone_factor();
  const double sigma1 =
      dead_zone_sign(x.theta_x, x.theta_x_dot, eps1, alpha_bar_x(), f, b.denominator);
  const double sigma2 =
      dead_zone_sign(x.theta_y, x.theta_y_dot, eps2, alpha_bar_y(), f, b.denominator);

  CmgCommand u;
  // eqs. (40), (41) with sigma in {-1, 0, 1}: W1 = alpha_bar sigma1, W2 = alpha_bar sigma2.
  u.u1 = b.alpha * s9 * sigma1 - b.alpha * c9 * sigma2;
  u.u2 = b.alpha * s9 * sigma2 + b.alpha * c9 * sigma1;
  // eq. (26): cancel the z-axis torque of the inner and middle gimbals.
  u.u3 = -(b.h / b.i_gimbals) * (x.theta1 * u.u1 + x.theta2 * u.u2);
  return u;
}

}  // namespace cosim
