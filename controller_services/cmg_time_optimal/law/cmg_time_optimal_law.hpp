#pragma once
// The suboptimal time-optimal feedback law for the CMG of NASA CR-66904 (section IV-C):
// inner/middle gimbal rates u1, u2 from eqs. (38)-(41) with the coupling terms eps1, eps2 of
// eq. (27) frozen at their current values, and the outer gimbal acceleration u3 from eq. (26),
// chosen to cancel the z-axis torque of the other two gimbals (x6' = 0 in eq. 23).
//
// Units are the report's: rad, rad/s, rad/s^2; H in ft-lb-s; inertias in slug-ft^2.
//
// Note: |u1|, |u2| can reach sqrt(2) alpha (both switching functions nonzero at x9 = pi/4):
// the report bounds the per-axis torque W1, W2 by alpha_bar (eq. 37), not each gimbal rate.

#include <numbers>

#include "cosim/types/cmg_types.hpp"

namespace cosim {

// How to read the OCR'd denominator of eqs. (38)-(41), printed "2 alpha_bar - eps1 sgn x1".
enum class SwitchingDenominator {
  // 2 (alpha_bar - eps sgn x): what the backward-trajectory derivation just above eq. (38)
  // gives, x1 = x2^2 / (2 (alpha_bar -/+ eps1)); the parentheses are taken as lost in the OCR.
  kDerived,
  // 2 alpha_bar - eps sgn x: the formula literally as printed.
  // Both keep Table II-like time ratios <= 1.5 in the closed loop (1 ms ZOH); kDerived reaches
  // 2e-5 rad slightly sooner in most cases, kAsPrinted entered 1e-5 rad ~0.2 s sooner in two
  // diagonal cases (x1 = x3) where kDerived lingers between 1e-5 and 2e-5 rad.
  kAsPrinted,
};

// The controller's design values. Deliberately separate from the plant's CmgParameters: the
// controller only knows the plant through these numbers (defaults: the report's data).
struct CmgTimeOptimalLawParameters {
  double h = 1000.0;                       // rotor angular momentum H, ft-lb-s
  double ix = 40000.0;                     // platform inertia I_x, slug-ft^2
  double iy = 40000.0;                     // platform inertia I_y, slug-ft^2
  double i_gimbals = 13.0;                 // I = I11 + I22 + I33, slug-ft^2 (eq. 19, section IV-C)
  double alpha = std::numbers::pi / 36.0;  // gimbal-rate bound, rad/s (5 deg/s, section IV-D)
  SwitchingDenominator denominator = SwitchingDenominator::kDerived;
};

class CmgTimeOptimalLaw {
 public:
  // Throws std::invalid_argument unless h, ix, iy, i_gimbals and alpha are > 0.
  explicit CmgTimeOptimalLaw(CmgTimeOptimalLawParameters p = {});

  // The command for the measured state (x1..x10 of eq. 22).
  CmgCommand compute(const CmgMeasurement& x) const;
  CmgCommand compute(const CmgState& x) const;
  CmgCommand operator()(const CmgMeasurement& x) const { return compute(x); }

  // alpha_bar = alpha H / I_x (eq. 37), the x-axis acceleration bound, rad/s^2; and the y-axis
  // one, alpha H / I_y (the report has I_x = I_y, so a single alpha_bar).
  double alpha_bar_x() const noexcept { return p_.alpha * p_.h / p_.ix; }
  double alpha_bar_y() const noexcept { return p_.alpha * p_.h / p_.iy; }
  const CmgTimeOptimalLawParameters& parameters() const noexcept { return p_; }

 private:
  CmgTimeOptimalLawParameters p_;
};

}  // namespace cosim
