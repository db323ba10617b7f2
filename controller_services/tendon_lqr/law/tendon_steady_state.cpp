#include "tendon_steady_state.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace cosim {
namespace {

Eigen::Vector3d accelerations(const TendonModel& model, const TendonState& x,
                              const std::array<double, 4>& I) {
  // evaluate() never throws for a slack tendon (u = 0 at a tilted position has negative
  // "tensions"): only the accelerations are needed here.
  const TendonEvaluation e = model.evaluate(x, {I[0], I[1], I[2], I[3]});
  if (e.violation && e.violation->kind == TendonDomainViolation::Kind::kSingularAngle)
    throw std::invalid_argument("steady_state_control: set-point outside the model's domain: " +
                                e.violation->description);
  return {e.state_dot.theta_dot, e.state_dot.phi_dot, e.state_dot.psi_dot};
}

}  // namespace

TendonSteadyState steady_state_control(const TendonModel& model, const TendonJointSetpoint& sp,
                                       double k) {
  if (model.state_size() != 6)
    throw std::invalid_argument("steady_state_control: needs the full 6-state model, got '" +
                                std::string(model.name()) + "'");
  TendonState x;
  x.theta = sp.theta;
  x.phi = sp.phi;
  x.psi = sp.psi;

  // Affine in u at zero velocity: a(u) = a0 + C u, with C's columns a(e_j) - a0.
  const Eigen::Vector3d a0 = accelerations(model, x, {0, 0, 0, 0});
  Eigen::Matrix4d M;
  Eigen::Vector4d rhs;
  for (int j = 0; j < 4; ++j) {
    std::array<double, 4> e{};
    e[static_cast<std::size_t>(j)] = 1.0;
    M.block<3, 1>(0, j) = accelerations(model, x, e) - a0;
  }
  M.row(3).setOnes();  // eq. (5.14)
  rhs << -a0, k;
  Eigen::FullPivLU<Eigen::Matrix4d> lu(M);
  if (!lu.isInvertible())
    throw std::runtime_error(
        "steady_state_control: equilibrium equations (5.1), (5.14) are "
        "singular at this set-point");
  const Eigen::Vector4d u = lu.solve(rhs);

  const std::array<double, 4> ua{u(0), u(1), u(2), u(3)};
  if (u.minCoeff() < 0.0) {
    std::ostringstream os;
    os.precision(6);
    os << "steady_state_control: no non-negative steady-state control at theta = " << sp.theta
       << " rad, phi = " << sp.phi << " rad, psi = " << sp.psi << " rad with sum u_f = k = " << k
       << " A (eq. 5.14):";
    for (int i = 0; i < 4; ++i)
      if (u(i) < 0.0) os << " u_f" << (i + 1) << " = " << u(i) << " A";
    os << " < 0 (u_f = [" << u(0) << ", " << u(1) << ", " << u(2) << ", " << u(3)
       << "] A); increase k";
    throw TendonSteadyStateError(os.str(), ua);
  }

  TendonSteadyState s;
  s.u_f = {u(0), u(1), u(2), u(3)};
  const TendonEvaluation e = model.evaluate(x, s.u_f);
  s.residual = std::max({std::abs(e.state_dot.theta_dot), std::abs(e.state_dot.phi_dot),
                         std::abs(e.state_dot.psi_dot)});
  s.wrapping = e.outputs.wrapping;
  return s;
}

}  // namespace cosim
