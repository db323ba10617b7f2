#include "cmg_polar_law.hpp"

#include <numbers>
#include <stdexcept>

namespace cosim {

CmgPolarLaw::CmgPolarLaw(CmgPolarLawParameters p) : p_(p) {
  const CmgPolarScaling& c = p_.scaling;
  const PolarTableParameters& t = p_.table;
  if (!(c.h > 0.0) || !(c.ix > 0.0) || !(c.iy > 0.0) || !(c.iz > 0.0) || !(p_.i_gimbals > 0.0) ||
      !(t.alpha > 0.0)) {
    throw std::invalid_argument("CmgPolarLaw: H, I_x, I_y, I_z, I and alpha must all be > 0");
  }
  if (!(t.psi_switch > 0.0) || t.psi_switch > std::numbers::pi || !(t.psi_zero_band >= 0.0) ||
      !(t.curve_band >= 0.0)) {
    throw std::invalid_argument("CmgPolarLaw: bad psi_switch, psi_zero_band or curve_band");
  }
}

PolarTableResult CmgPolarLaw::table_control(const CmgState& x) const {
  const CmgPolarState q = to_polar(x, p_.scaling);
  if (p_.which == PolarTable::kReduced) return polar_table_a1(q.p, q.r, q.psi, k(), p_.table);
  return polar_table_a2(q.p, q.r, q.psi, q.s, q.eta, q.y10, p_.table);
}

CmgCommand CmgPolarLaw::compute(const CmgMeasurement& x) const { return compute(to_state(x)); }

CmgCommand CmgPolarLaw::compute(const CmgState& x) const {
  const CmgPolarState q = to_polar(x, p_.scaling);
  const PolarTableResult t = p_.which == PolarTable::kReduced
                                 ? polar_table_a1(q.p, q.r, q.psi, k(), p_.table)
                                 : polar_table_a2(q.p, q.r, q.psi, q.s, q.eta, q.y10, p_.table);
  const GimbalFrameControl v = v_from_w(t.w, q.theta());  // eqs. (81), (82)
  CmgCommand u;
  u_from_v(v, x.theta3, u.u1, u.u2);  // inverse of eqs. (51), (52)
  // eq. (103) (= eq. 26): u3 = -s s'/L = -(H/I)(x7 u1 + x8 u2), so that y6' = 0 (eq. 102).
  u.u3 = -(p_.scaling.h / p_.i_gimbals) * (x.theta1 * u.u1 + x.theta2 * u.u2);
  return u;
}

}  // namespace cosim
