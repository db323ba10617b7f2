#pragma once
// The time + energy feedback law of NASA CR-66904 section IV-E ("minimum power control"): the
// time-optimal law of eqs. (38)-(41) with a dead zone added to each switching curve, the dead
// band widening with the weighting factor k_bar of
//   J2 = integral [ 2 k_bar |H u1 u2| + k_bar |I x10 u3| + 1 ] dt          (section IV-E)
// (k_bar = 0: minimum time; k_bar -> infinity: minimum energy, infinite time). u3 is eq. (26).
//
// Derivation of the dead-zone boundaries (the OCR of the section's control expression is
// garbled, and the report gives no switching curves, only "add a dead zone to the time-optimal
// switching curves; its width is a function of k_bar", and Figure 11):
//  * The report's Hamiltonian for J3 = integral [2 k_bar |H u1 u2| + 1] dt with u2 = +-alpha is
//      H = lambda1 x2 - lambda2 eps1 -+ lambda2 alpha (H/I_x) cos x9
//          - 2 k_bar alpha H [ (lambda2 sin x9 / (2 k_bar alpha I_x)) u1 + |u1| ] - 1,
//    maximised by the bang-off-bang (OCR decision: the braces/parentheses re-derived)
//      u1 = -alpha sgn(lambda2) sgn(sin x9) { sgn(|lambda2 sin x9| - 2 k_bar alpha I_x) + 1 } / 2:
//    full rate only where |lambda2 sin x9| > 2 k_bar alpha I_x, zero in the dead zone.
//    Read per axis: a second of full authority (|W| = alpha_bar = alpha H / I_x) costs
//    kappa = 2 k_bar H alpha^2 relative to a second of time (the |2 H u1 u2| integrand at
//    |u1| = |u2| = alpha), the threshold above being |lambda2| alpha_bar > kappa once the sin x9
//    effectiveness of u1 is replaced by the combined authority alpha_bar of eqs. (38)-(41).
//  * So each axis (eps frozen, as in section IV-C) is p'' = -(eps + alpha_bar sigma),
//    sigma in {-1, 0, +1}, with cost integral (1 + kappa |sigma|) dt: the classical time-fuel
//    double integrator. With the Hamiltonian constant (= 0, free final time) and lambda2 linear
//    in t: on the coast, lambda1 = 1/v_c and lambda2 sweeps the dead zone (-kappa, kappa)/alpha_bar
//    in 2 kappa |v_c| / alpha_bar seconds, covering 2 kappa v_c^2 / alpha_bar; the final arc covers
//    v_c^2 / (2 alpha_bar). Hence the coast starts on
//      gamma_k:  p = -(1 + 4 kappa) v|v| / (2 alpha_bar)
//    and ends on the time-optimal curve gamma_0: p = -v|v| / (2 alpha_bar). Between them (on the
//    side where the axis moves toward 0) the control is off: that band is the dead zone.
//  * With eps != 0 the time-optimal curve of eq. (38) has denominator D = 2(alpha_bar - eps sgn p)
//    (see CmgTimeOptimalLaw's SwitchingDenominator); gamma_k is taken as that curve stretched by
//    (1 + 4 kappa): p + (1 + 4 kappa) v|v| / D = 0 (exact for eps = 0, an approximation otherwise).
//  * Feedback: s0 = p + v|v|/D, sk = p + (1 + 4 kappa) v|v|/D. If sgn s0 == sgn sk the axis is
//    driven as in eq. (38), sigma = sgn s0; if they differ the state is in the dead band and
//    sigma = 0. kappa = 0 gives sk = s0: exactly the time-optimal law.
// Then u1, u2 follow eqs. (40), (41) with these sigma (W1 = alpha_bar sigma1, W2 = alpha_bar
// sigma2), and u3 = -(H/I)(x7 u1 + x8 u2), eq. (26).
//
// Units are the report's: rad, rad/s, rad/s^2; H in ft-lb-s; inertias in slug-ft^2; k_bar in
// s/(ft-lb) (per unit power), so kappa is dimensionless.

#include "cmg_time_optimal_law.hpp"
#include "cosim/types/cmg_types.hpp"

namespace cosim {

struct CmgTimeEnergyLawParameters {
  // H, I_x, I_y, I, alpha and the eq. (38) denominator reading, as for the time-optimal law.
  CmgTimeOptimalLawParameters base{};
  // The weighting factor k_bar of J2 (section IV-E), s/(ft-lb). 0: the time-optimal law.
  double k_bar = 0.0;
};

class CmgTimeEnergyLaw {
 public:
  // Throws std::invalid_argument unless the base parameters are valid (as CmgTimeOptimalLaw)
  // and k_bar >= 0.
  explicit CmgTimeEnergyLaw(CmgTimeEnergyLawParameters p = {});

  CmgCommand compute(const CmgMeasurement& x) const;
  CmgCommand compute(const CmgState& x) const;
  CmgCommand operator()(const CmgMeasurement& x) const { return compute(x); }

  // kappa = 2 k_bar H alpha^2: the energy price of one second at full authority (see above).
  double kappa() const noexcept;
  // The factor 1 + 4 kappa by which the coast-start curve gamma_k stretches gamma_0.
  double dead_zone_factor() const noexcept { return 1.0 + 4.0 * kappa(); }
  double alpha_bar_x() const noexcept { return p_.base.alpha * p_.base.h / p_.base.ix; }
  double alpha_bar_y() const noexcept { return p_.base.alpha * p_.base.h / p_.base.iy; }
  const CmgTimeEnergyLawParameters& parameters() const noexcept { return p_; }

 private:
  CmgTimeEnergyLawParameters p_;
};

}  // namespace cosim
