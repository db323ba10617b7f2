#include "reduced_tendon_model.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "tendon_geometry.hpp"

namespace cosim {

ReducedTendonModel::ReducedTendonModel(TendonParameters p) : p_(p), l0_(reduced_rest_lengths(p_)) {}

TendonEvaluation ReducedTendonModel::evaluate(const TendonState& x, const TendonCommand& u) const {
  TendonEvaluation e;
  const double th = x.theta, ph = x.phi, thd = x.theta_dot, phd = x.phi_dot;
  const double half_pi = 0.5 * std::numbers::pi;
  if (!(std::abs(th) < half_pi) || !(std::abs(ph) < half_pi)) {
    // Note after eq. (2.62): det N > 0 only for theta, phi strictly inside (-pi/2, pi/2).
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    e.state_dot = {nan, nan, nan, nan, nan, nan};
    e.outputs.F.fill(nan);
    e.outputs.gamma.fill(nan);
    e.outputs.l.fill(nan);
    e.outputs.wrapping = TendonWrapping::kNotModelled;
    e.violation = make_singular_angle_violation(th, ph, x.psi, "N of eq. (2.58) singular");
    return e;
  }
  const TendonParameters& p = p_;
  const TendonGeometry geo = reduced_tendon_geometry(p, th, ph);
  const auto& l = geo.l;
  // Derivatives of eq. (2.52): index 0 = theta, 1 = phi (exact, see tendon_jet.hpp).
  const auto ratio = [&](int i, int k) {
    return l[static_cast<std::size_t>(i)].g[k] / l[static_cast<std::size_t>(i)].v;
  };
  const auto ratio2 = [&](int i, int j, int k) {
    return l[static_cast<std::size_t>(i)].hess(j, k) / l[static_cast<std::size_t>(i)].v;
  };
  // Eq. (2.57). (l_1, l_2 depend on theta only: dl/dtheta is the partial.)
  const double L1t = ratio(0, 0) - ratio(1, 0);
  const double L2t = ratio(2, 0) - ratio(3, 0);
  const double L1tt = ratio2(0, 0, 0) - ratio2(1, 0, 0);
  const double L2tt = ratio2(2, 0, 0) - ratio2(3, 0, 0);
  const double L2p = ratio(2, 1) - ratio(3, 1);
  const double L2pp = ratio2(2, 1, 1) - ratio2(3, 1, 1);
  const double L2tp = ratio2(2, 0, 1) - ratio2(3, 0, 1);
  const double sth = std::sin(th), cth = std::cos(th), cph = std::cos(ph);
  const double ab = p.a * p.b, st = p.s * p.t, r2 = p.r * p.r;
  const double e_ = st * std::sin(ph) * sth / (ab * cth);
  const double Kr = p.K * p.r, Jm = p.Jm, Bm = p.Bm, J = p.J;

  // Eq. (2.58).
  const double n11 = J * r2 / (ab * cth) + Jm * L1t - Jm * e_ * L2t;
  const double n12 = -Jm * e_ * L2p;
  const double n21 = Jm * L2t;
  const double n22 = J * r2 * cth / (st * cph) + Jm * L2p;

  // Right-hand side of eq. (2.59) before N^-1. OCR: the memo prints "phi B_m", "theta B_m" and
  // "theta^2 J_m" in eqs. (2.55)-(2.56); from eq. (2.53) (friction B_m dl/dt, inertia J_m
  // d2l/dt2) they are phi_dot B_m, theta_dot B_m and theta_dot^2 J_m, as eq. (2.59) prints.
  const double c1 =
      -Kr * u.I1 / l[0].v + Kr * u.I2 / l[1].v + e_ * Kr * u.I3 / l[2].v - e_ * Kr * u.I4 / l[3].v;
  const double c2 = -Kr * u.I3 / l[2].v + Kr * u.I4 / l[3].v;
  const double mg = p.m * p.g;
  double rhs1 = c1 + mg * std::tan(th) * cph * p.d * r2 / ab;
  double rhs2 = c2 + mg * std::tan(ph) * p.d * r2 / st;
  rhs1 += e_ * Bm * L2p * phd + (-Bm * L1t + e_ * Bm * L2t) * thd;
  rhs2 += -Bm * L2p * phd - Bm * L2t * thd;
  rhs1 += e_ * Jm * L2tp * 2.0 * thd * phd;
  rhs2 += (J * r2 * sth / (st * cph) - Jm * L2tp) * 2.0 * thd * phd;
  rhs1 += (e_ * Jm * L2pp - J * r2 * sth / ab) * phd * phd;
  rhs2 += -Jm * L2pp * phd * phd;
  rhs1 += (-Jm * L1tt + e_ * Jm * L2tt) * thd * thd;
  rhs2 += -Jm * L2tt * thd * thd;

  const double det = n11 * n22 - n12 * n21;
  const double thdd = (n22 * rhs1 - n12 * rhs2) / det;
  const double phdd = (n11 * rhs2 - n21 * rhs1) / det;
  e.state_dot = {thd, phd, 0.0, thdd, phdd, 0.0};

  // Eq. (2.53): F_i = (K I_i + (J_m/r) l_i_ddot + (B_m/r) l_i_dot) / r, from eqs. (2.42)-(2.45).
  const std::array<double, 4> I{u.I1, u.I2, u.I3, u.I4};
  for (std::size_t i = 0; i < 4; ++i) {
    const TendonJet& li = l[i];
    const double ldot = li.g[0] * thd + li.g[1] * phd;
    const double lddot = li.g[0] * thdd + li.g[1] * phdd + li.hess(0, 0) * thd * thd +
                         2.0 * li.hess(0, 1) * thd * phd + li.hess(1, 1) * phd * phd;
    e.outputs.F[i] = (p.K * I[i] + (Jm * lddot + Bm * ldot) / p.r) / p.r;
    e.outputs.l[i] = li.v;
    e.outputs.gamma[i] = (l0_[i] - li.v) / p.r;  // eq. (2.43)
  }
  e.outputs.wrapping = TendonWrapping::kNotModelled;
  e.violation = check_tensions(th, ph, x.psi, e.outputs.F, p.tension_tolerance);
  return e;
}

}  // namespace cosim
