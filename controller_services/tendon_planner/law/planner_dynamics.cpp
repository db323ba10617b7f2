#include "planner_dynamics.hpp"

#include <limits>

namespace cosim {

namespace {

// The planner ignores slack tendons (header); an infinite tolerance keeps the model from
// building a violation report (with its formatted message) on every evaluation, which was
// about half of the planner's run time. The dynamics do not depend on the tolerance.
TendonParameters without_tension_check(TendonParameters p) {
  p.tension_tolerance = std::numeric_limits<double>::infinity();
  return p;
}

}  // namespace

PlannerDynamics::PlannerDynamics(TendonParameters p, double jacobian_step)
    : params_(p), model_(without_tension_check(p)), h_(jacobian_step) {}

PlanVec PlannerDynamics::f(const PlanVec& x, const PlanVec& u) const {
  TendonState s;
  s.theta = x[0], s.phi = x[1], s.theta_dot = x[2], s.phi_dot = x[3];
  const TendonEvaluation e = model_.evaluate(s, TendonCommand{u[0], u[1], u[2], u[3]});
  return {e.state_dot.theta, e.state_dot.phi, e.state_dot.theta_dot, e.state_dot.phi_dot};
}

PlanMat PlannerDynamics::dfdx(const PlanVec& x, const PlanVec& u) const { return dfdx(x, u, h_); }

PlanMat PlannerDynamics::dfdx(const PlanVec& x, const PlanVec& u, double h) const {
  PlanMat a{};
  for (std::size_t j = 0; j < 4; ++j) {
    PlanVec xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const PlanVec fp = f(xp, u), fm = f(xm, u);
    // The first two rows are x_dot_1 = x_3, x_dot_2 = x_4 (eq. 2.60): exact 0/1 entries.
    for (std::size_t i = 0; i < 4; ++i) a[i][j] = (fp[i] - fm[i]) / (2.0 * h);
  }
  a[0] = {0.0, 0.0, 1.0, 0.0};
  a[1] = {0.0, 0.0, 0.0, 1.0};
  return a;
}

PlanMat PlannerDynamics::dfdu(const PlanVec& x) const {
  // Eq. (3.19): b_ij = 0 for the two kinematic rows; eq. (3.18) for the two dynamic ones.
  PlanMat b{};
  const PlanVec f0 = f(x, PlanVec{});
  for (std::size_t j = 0; j < 4; ++j) {
    PlanVec e{};
    e[j] = 1.0;
    const PlanVec fj = f(x, e);
    for (std::size_t i = 2; i < 4; ++i) b[i][j] = fj[i] - f0[i];
  }
  return b;
}

}  // namespace cosim
