// tendon_plan_executor: the regulator half of AI Memo 617's split (section 6.4, figure 6-7) as a
// process (issue 18). It runs the TendonPlans that a tendon_planner sends on its event port:
// from the step a plan arrives (its start_step), phase 1 applies the plan's open-loop cells,
// then phase 2 the LQR u = u_f - G (x - x_f) of eq. (6.3) with the plan's u_f and G, clamped to
// 0 <= u <= u_max (eq. 5.13), until the next plan interrupts it at the step that one arrives.
// The same TwoPhaseSupervisor as tendon_two_phase does the work, so with no planning delay the
// commands are bit for bit those of the single-process controller.
//
// Before the first plan it holds `hold` (default upright) with the LQR designed there at start,
// so that a planning delay leaves the arm regulated where it is rather than falling.
//
// Events: `plan` (a plan taken over: its id, target and t_f), `phase` (phase 2 takes over),
// `saturation` (first clamp of each motor in phase 2).
#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include "cosim/core/require_finite.hpp"
#include "cosim/service_registry/service_entries.hpp"
#include "full_tendon_model.hpp"
#include "plan_message.hpp"
#include "tendon_controller_settings.hpp"
#include "tendon_lqr_design.hpp"
#include "tendon_target_settings.hpp"
#include "two_phase_events.hpp"
#include "two_phase_supervisor.hpp"

namespace {

struct Executor {
  std::unique_ptr<cosim::TwoPhaseSupervisor> supervisor;
  cosim::TwoPhaseEvents events{"first time for this plan"};
};

void configure(cosim::ParticipantRuntime& rt) {
  const cosim::Settings& s = rt.settings();
  const double u_max = cosim::tendon_u_max_from(s);
  const cosim::TendonLqrOptions lqr = cosim::tendon_lqr_options_from(s);
  const cosim::TendonJointSetpoint hold = cosim::tendon_target_from(s.child("hold"));

  auto ex = std::make_shared<Executor>();
  ex->supervisor = std::make_unique<cosim::TwoPhaseSupervisor>(u_max);
  // The hold: a plan with no open-loop phase, the regulator of `hold` from t = 0.
  try {
    const cosim::TendonLqrDesign d = cosim::design_tendon_lqr(cosim::FullTendonModel{}, hold, lqr);
    cosim::TwoPhasePlan h;
    h.target = hold;
    h.profile_target = {hold.theta, hold.phi, 0.0};
    h.u_f = d.steady.u_f;
    h.G = d.G;
    h.source = "hold";
    ex->supervisor->execute(std::move(h), 0);
  } catch (const std::exception& e) {
    s.fail("hold", std::string("no regulator for this hold target (chapter 5): ") + e.what());
  }
  rt.declare_memoryless();  // no handover yet (issue 18: executor standbys)

  auto& state = rt.input<cosim::TendonArmState>("state");
  auto& plan = rt.event_input<cosim::TendonPlan>("plan");
  auto& command = rt.output<cosim::TendonArmCommand>("command");
  rt.on_outputs([ex, &rt, &state, &plan, &command](const cosim::StepContext& ctx) {
    if (plan.changed(ctx.step)) {
      const cosim::TendonPlan& m = *plan.latest(ctx.step);
      const cosim::TwoPhasePlan& p = ex->supervisor->execute(cosim::from_message(m), ctx.t_ns);
      const cosim::PlanStamp st = cosim::stamp_of(m);
      char d[300];
      std::snprintf(d, sizeof(d),
                    "plan %lld (target %lld, requested at step %lld) from t = %.3f s: t_f = %.3f "
                    "s, %zu cells",
                    static_cast<long long>(st.plan_id), static_cast<long long>(st.target_id),
                    static_cast<long long>(st.request_step), ctx.t(), p.profile.t_f(),
                    p.profile.cells.size());
      rt.report_event(ctx.step, "plan", d);
      ex->events.new_plan();
    }
    const cosim::TendonArmState& m = state.at(ctx.step);
    cosim::require_finite(m, "state", ctx.step);
    const cosim::TendonState x{m.theta, m.phi, m.psi, m.theta_dot, m.phi_dot, m.psi_dot};
    const cosim::TwoPhaseOutput out = ex->supervisor->step(ctx.t_ns, x);
    ex->events.after_step(rt, ctx, out, *ex->supervisor, m);
    command.publish(ctx, {out.u.I1, out.u.I2, out.u.I3, out.u.I4});
  });
}

}  // namespace

namespace cosim::services {

const ServiceEntry& tendon_plan_executor() {
  static const ServiceEntry entry{
      "tendon_plan_executor",
      "tendon_plan_executor: runs TendonPlans (open loop, then the LQR of eq. 6.3)", configure};
  return entry;
}

}  // namespace cosim::services
