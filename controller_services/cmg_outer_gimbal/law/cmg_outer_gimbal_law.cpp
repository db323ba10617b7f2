#include "cmg_outer_gimbal_law.hpp"

#include <cmath>
#include <stdexcept>

namespace cosim {

namespace {

double sgn(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }

}  // namespace

CmgOuterGimbalLaw::CmgOuterGimbalLaw(CmgOuterGimbalLawParameters p) : p_(p) {
  if (!(p_.iz > 0.0) || !(p_.i_gimbals > 0.0) || !(p_.beta > 0.0)) {
    throw std::invalid_argument("CmgOuterGimbalLaw: I_z, I and beta must all be > 0");
  }
}

double CmgOuterGimbalLaw::switching_function(double x5, double x6) const noexcept {
  // Section IV-C: x5 + I_z x6|x6| / (2 I beta) = x5 + x6|x6| / (2 delta) (see the header).
  return x5 + x6 * std::abs(x6) / (2.0 * delta());
}

CmgCommand CmgOuterGimbalLaw::compute(const CmgMeasurement& x) const {
  return compute(to_state(x));
}

CmgCommand CmgOuterGimbalLaw::compute(const CmgState& x) const {
  CmgCommand u;  // u1 = u2 = 0: the inner and middle gimbals are held (section IV-C)
  u.u3 = -p_.beta * sgn(switching_function(x.theta_z, x.theta_z_dot));
  return u;
}

}  // namespace cosim
