#pragma once
// Online mode of the two-phase controller (ours; the memo's PDP 11/45 could not do this, section
// 6.1): for the exact target, the time-optimal open-loop control of chapters 3-4
// (plan_time_optimal: bounded conjugate gradient on the reduced model, free final time) and the
// LQR of chapter 5 (design_tendon_lqr on the full model: u_f of eqs. 5.1/5.14, G of eqs.
// 5.9-5.12), both with the same appendix G parameters (planner.parameters). The planner works on
// the reduced model, so psi is not moved in phase 1 (the memo's own limitation, section 7.2 item
// 2); phase 2 regulates it.
//
// Units: rad, A, s.

#include "tendon_lqr_design.hpp"
#include "time_optimal_planner.hpp"
#include "two_phase_plan.hpp"

namespace cosim {

class OnlinePlanSource final : public TwoPhasePlanSource {
 public:
  explicit OnlinePlanSource(PlannerOptions planner = {}, TendonLqrOptions lqr = {});
  const char* mode() const noexcept override { return "online"; }
  // Throws std::invalid_argument: target outside eq. (6.1), no steady state with u_f >= 0, or a
  // plan that does not reach the target within the planner's tolerance.
  TwoPhasePlan plan(const TendonJointSetpoint& target) const override;
  // The same from the state x0 (a planner process planning from where the arm is; ours, issue
  // 18): phase 1 starts at x0's (theta, phi, theta_dot, phi_dot); x0 at upright rest is plan().
  TwoPhasePlan plan_from(const TendonState& x0, const TendonJointSetpoint& target) const;

  const PlannerOptions& planner_options() const noexcept { return planner_; }

 private:
  PlannerOptions planner_;
  TendonLqrOptions lqr_;
};

}  // namespace cosim
