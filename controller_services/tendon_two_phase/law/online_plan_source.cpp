#include "online_plan_source.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "full_tendon_model.hpp"

namespace cosim {

OnlinePlanSource::OnlinePlanSource(PlannerOptions planner, TendonLqrOptions lqr)
    : planner_(std::move(planner)), lqr_(std::move(lqr)) {}

TwoPhasePlan OnlinePlanSource::plan(const TendonJointSetpoint& target) const {
  return plan_from(TendonState{}, target);
}

TwoPhasePlan OnlinePlanSource::plan_from(const TendonState& x0,
                                         const TendonJointSetpoint& target) const {
  require_in_working_space(target);
  const auto t0 = std::chrono::steady_clock::now();
  TwoPhasePlan p;
  p.target = target;
  // Phase 2 first: a target without a feasible steady state (some u_fi < 0, eq. 5.13) is refused
  // before the (longer) planning.
  TendonLqrDesign d;
  try {
    d = design_tendon_lqr(FullTendonModel{planner_.parameters}, target, lqr_);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("no regulator for this target (chapter 5): ") +
                                e.what());
  }
  p.u_f = d.steady.u_f;
  p.G = d.G;
  // Phase 1: the time-optimal control from x0 (upright rest in section 4.3) to (theta_f, phi_f)
  // at rest; psi is not part of the reduced model.
  const PlanResult r = plan_time_optimal(PlanVec{x0.theta, x0.phi, x0.theta_dot, x0.phi_dot},
                                         target.theta, target.phi, planner_);
  if (!r.reached) {
    char msg[256];
    std::snprintf(msg, sizeof(msg),
                  "the time-optimal planner did not reach (theta, phi) = (%.4f, %.4f) rad within "
                  "its tolerance (terminal error %.2e, %.2e rad after %d cells)",
                  target.theta, target.phi, r.terminal_error[0], r.terminal_error[1], r.steps);
    throw std::invalid_argument(msg);
  }
  p.profile_target = {target.theta, target.phi, 0.0};
  p.profile.dt = r.dt;
  p.profile.cells.reserve(r.controls.size());
  for (const PlanVec& u : r.controls) p.profile.cells.push_back({u[0], u[1], u[2], u[3]});
  p.planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  char src[200];
  std::snprintf(src, sizeof(src),
                "online: plan_time_optimal %d cells (t_f = %.3f s, pair %s bang-bang), LQR "
                "Riccati residual %.1e",
                r.steps, r.t_min, to_string(r.bang_bang.pair), d.riccati_residual);
  p.source = src;
  return p;
}

}  // namespace cosim
