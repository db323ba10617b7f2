#include "cmg_time_energy_law.hpp"

#include <cmath>
#include <stdexcept>

#include "cmg_gimbal_command.hpp"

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
  const CmgCoupling e = coupling_accelerations(x, c9, s9, b.h, b.ix, b.iy);  // eq. (27)
  const double f = dead_zone_factor();
  const double sigma1 =
      dead_zone_sign(x.theta_x, x.theta_x_dot, e.eps1, alpha_bar_x(), f, b.denominator);
  const double sigma2 =
      dead_zone_sign(x.theta_y, x.theta_y_dot, e.eps2, alpha_bar_y(), f, b.denominator);
  // eqs. (40), (41) with sigma in {-1, 0, 1}, and eq. (26).
  return gimbal_command(x, c9, s9, sigma1, sigma2, b.alpha, b.h, b.i_gimbals);
}

}  // namespace cosim
