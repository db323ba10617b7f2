#include "full_tendon_model.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "tendon_geometry.hpp"

namespace cosim {

FullTendonModel::FullTendonModel(TendonParameters p) : p_(p), l0_(full_rest_lengths(p_)) {}

TendonEvaluation FullTendonModel::evaluate(const TendonState& x, const TendonCommand& u) const {
  TendonEvaluation e;
  const TendonParameters& p = p_;
  // One sin/cos per angle for the whole evaluation (domain check, geometry, dynamics).
  const TendonAngleTrig tr = tendon_angle_trig(x.theta, x.phi, x.psi);
  if (auto why = full_geometry_domain_error(p, x.theta, x.phi, tr)) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    e.state_dot = {nan, nan, nan, nan, nan, nan};
    e.outputs.F.fill(nan);
    e.outputs.gamma.fill(nan);
    e.outputs.l.fill(nan);
    e.violation = make_singular_angle_violation(x.theta, x.phi, x.psi, *why);
    return e;
  }
  const double sth = tr.sth, cth = tr.cth;
  const double sph = tr.sph, cph = tr.cph;
  const double sps = tr.sps, cps = tr.cps;
  const double thd = x.theta_dot, phd = x.phi_dot, psd = x.psi_dot;
  const Eigen::Vector3d qd(thd, phd, psd);

  // Omega = A(q) q_dot, eq. (2.41).
  Eigen::Matrix3d A;
  A << cps, cth * sps, 0.0, -sps, cth * cps, 0.0, 0.0, -sth, 1.0;
  const Eigen::Vector3d Om = A * qd;
  // (dA/dt) q_dot, so that d(Omega)/dt = A q_ddot + (dA/dt) q_dot.
  const Eigen::Vector3d Adot_qd(-sps * psd * thd + (-sth * thd * sps + cth * cps * psd) * phd,
                                -cps * psd * thd + (-sth * thd * cps - cth * sps * psd) * phd,
                                -cth * thd * phd);
  const Eigen::Vector3d D(p.J, p.J, p.J3);  // J1 = J2 = J, eq. (2.40)

  // Euler's equations (2.39): D dOmega/dt = T + gyroscopic terms.
  Eigen::Matrix3d M = D.asDiagonal() * A;
  Eigen::Vector3d rhs(p.J - p.J3, p.J3 - p.J, 0.0);
  rhs = rhs.cwiseProduct(Eigen::Vector3d(Om(1) * Om(2), Om(2) * Om(0), 0.0));
  rhs -= D.cwiseProduct(Adot_qd);
  // Gravity: m g (OG x GD), eqs. (2.33)-(2.34), the last terms of (2.36)-(2.37).
  const double mgd = p.m * p.g * p.d;
  rhs += Eigen::Vector3d(mgd * (sph * sps + cph * sth * cps), mgd * (sph * cps - cph * sth * sps),
                         0.0);

  const TendonGeometry geo = full_tendon_geometry(p, x.theta, x.phi, x.psi, tr);
  const std::array<double, 4> I{u.I1, u.I2, u.I3, u.I4};
  const double r2 = p.r * p.r;
  std::array<Eigen::Vector3d, 4> grad;
  std::array<double, 4> ldot{}, curv{};
  for (std::size_t i = 0; i < 4; ++i) {
    const TendonJet& li = geo.l[i];
    grad[i] = Eigen::Vector3d(li.g[0], li.g[1], li.g[2]);
    Eigen::Matrix3d H;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) H(a, b) = li.hess(a, b);
    ldot[i] = grad[i].dot(qd);  // eq. (2.44): r gamma_dot = -l_dot
    curv[i] = qd.dot(H * qd);   // the q_dot^T (d2l/dq2) q_dot part of eq. (2.45)
    const Eigen::Vector3d c(geo.moment[i][0], geo.moment[i][1], geo.moment[i][2]);
    // F_i = K I_i / r + (J_m l_ddot + B_m l_dot) / r^2 from eqs. (2.42)-(2.45); the q_ddot part
    // of l_ddot moves to the left-hand side (the J_m/r^2 c_ij dl_j/dq terms of eqs. B.1-B.3).
    // OCR: appendix B prints "theta B_m/r^2", "theta^2 J_m/r^2", "2 theta phi ..." in (B.1)-(B.2);
    // they are theta_dot B_m/r^2, theta_dot^2 J_m/r^2, 2 theta_dot phi_dot ... as in (B.3).
    M -= (p.Jm / r2) * c * grad[i].transpose();
    rhs += c * (p.K * I[i] / p.r + (p.Jm * curv[i] + p.Bm * ldot[i]) / r2);
  }
  const Eigen::Vector3d qdd = M.partialPivLu().solve(rhs);  // eq. (B.6)
  e.state_dot = {thd, phd, psd, qdd(0), qdd(1), qdd(2)};

  for (std::size_t i = 0; i < 4; ++i) {
    const double lddot = grad[i].dot(qdd) + curv[i];                           // eq. (2.45)
    e.outputs.F[i] = p.K * I[i] / p.r + (p.Jm * lddot + p.Bm * ldot[i]) / r2;  // eq. (2.42)
    e.outputs.l[i] = geo.l[i].v;
    e.outputs.gamma[i] = (l0_[i] - geo.l[i].v) / p.r;  // eq. (2.43)
  }
  e.outputs.wrapping = geo.wrapping;
  e.violation = check_tensions(x.theta, x.phi, x.psi, e.outputs.F, p.tension_tolerance);
  return e;
}

}  // namespace cosim
