#pragma once
// The outer-gimbal z-axis bang-bang law of NASA CR-66904 section IV-C: with the inner and
// middle gimbals at rest (u1 = u2 = 0), eq. (23) reduces to
//   x5' = x6,  x6' = (I / I_z) u3,  |u3| <= beta,
// and the minimum-time law for u3 is
//   u3 = -beta sgn[ x5 + x6 |x6| / (2 delta) ],  delta = I beta / I_z
//      = -beta sgn[ x5 + I_z x6 |x6| / (2 I beta) ].
// OCR decision: the report prints the coefficient as "z/(2 I beta)"; x6' = (I/I_z) u3 (eq. 23,
// last term of the x6' line; the OCR also drops the I_z there: "1/1 u3") makes the bound on x6'
// delta = I beta / I_z, so the time-optimal switching curve is x5 = -x6|x6|/(2 delta), i.e. the
// coefficient is I_z / (2 I beta). Sign: for x5 > 0 at rest, u3 = -beta gives x6' < 0 (toward 0).
//
// The report uses this law only to show that the outer gimbal is too weak a z-axis torquer
// (25.5 s for 1.2e-3 rad/s); it is not combined with the x-y laws.
//
// Units are the report's: rad, rad/s, rad/s^2; inertias in slug-ft^2.

#include "cosim/types/cmg_types.hpp"

namespace cosim {

struct CmgOuterGimbalLawParameters {
  double iz = 20000.0;      // platform inertia I_z, slug-ft^2 (text after eq. 20)
  double i_gimbals = 13.0;  // I = I11 + I22 + I33, slug-ft^2 (eq. 19, section IV-C)
  double beta = 0.1745;     // outer-gimbal acceleration bound |u3| <= beta, rad/s^2 (IV-C)
};

class CmgOuterGimbalLaw {
 public:
  // Throws std::invalid_argument unless iz, i_gimbals and beta are > 0.
  explicit CmgOuterGimbalLaw(CmgOuterGimbalLawParameters p = {});

  // u1 = u2 = 0 and u3 = -beta sgn[x5 + x6|x6|/(2 delta)] (sgn 0 = 0: at the origin, or exactly
  // on the switching curve, u3 = 0).
  CmgCommand compute(const CmgMeasurement& x) const;
  CmgCommand compute(const CmgState& x) const;
  CmgCommand operator()(const CmgMeasurement& x) const { return compute(x); }

  // delta = I beta / I_z, rad/s^2 (1.134e-4 with the report's data).
  double delta() const noexcept { return p_.i_gimbals * p_.beta / p_.iz; }
  // The switching function x5 + x6|x6|/(2 delta) whose sign the law uses, rad.
  double switching_function(double x5, double x6) const noexcept;
  const CmgOuterGimbalLawParameters& parameters() const noexcept { return p_; }

 private:
  CmgOuterGimbalLawParameters p_;
};

}  // namespace cosim
