#pragma once
// The polar-coordinate feedback law of NASA CR-66904 section IV-G and the appendix, as a
// CmgCommand from the 10-state CmgState: transform (eqs. 45-86, cmg_polar_state.hpp), choose
// (w1, w2) from Table A-2 (or Table A-1) with the Figure A-1 psi = +-pi/6 switch
// (polar_feedback_table.hpp), rotate back to (v1, v2) (eqs. 81, 82) and (u1, u2) (inverse of
// eqs. 51, 52), and set u3 = -(H/I)(x7 u1 + x8 u2) (eq. 103 = eq. 26), keeping y6' = 0.
// The z-axis states y5, y6 are not driven: the report found the outer gimbal too weak for that
// (section IV-C) and tested this law only on the five states theta_x, theta_y, their rates and
// theta3_dot.
//
// Units are the report's (rad, rad/s, rad/s^2; H in ft-lb-s; inertias in slug-ft^2).
// Note: with the square region |u1|, |u2| can reach sqrt(2) alpha.

#include "cmg_polar_state.hpp"
#include "cosim/types/cmg_types.hpp"
#include "polar_feedback_table.hpp"

namespace cosim {

enum class PolarTable {
  kGeneral,  // Table A-2: uses the measured y10, s, eta
  kReduced,  // Table A-1: assumes eta = 0, s = r, y10 = K r^2
};

struct CmgPolarLawParameters {
  CmgPolarScaling scaling{};     // H, I_x, I_y, I_z of the transformation
  double i_gimbals = 13.0;       // I = I11 + I22 + I33, slug-ft^2 (eqs. 19, 26)
  PolarTableParameters table{};  // alpha, psi switch, bands, control region
  PolarTable which = PolarTable::kGeneral;
};

class CmgPolarLaw {
 public:
  // Throws std::invalid_argument unless H, I_x, I_y, I_z, I and alpha are > 0, and
  // 0 < psi_switch <= pi, psi_zero_band >= 0, curve_band >= 0.
  explicit CmgPolarLaw(CmgPolarLawParameters p = {});

  CmgCommand compute(const CmgMeasurement& x) const;
  CmgCommand compute(const CmgState& x) const;
  CmgCommand operator()(const CmgMeasurement& x) const { return compute(x); }

  // The table result (w1, w2 and the case number) behind compute(x).
  PolarTableResult table_control(const CmgState& x) const;
  // K = -H/(2I), eq. (103).
  double k() const noexcept { return -p_.scaling.h / (2.0 * p_.i_gimbals); }
  const CmgPolarLawParameters& parameters() const noexcept { return p_; }

 private:
  CmgPolarLawParameters p_;
};

}  // namespace cosim
