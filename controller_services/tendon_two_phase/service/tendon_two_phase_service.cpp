// tendon_two_phase: the overall control structure of AI Memo 617 chapter 6 as a controller
// process. The set-point command is the scenario's `target`, issued when the run starts (t = 0,
// the arm upright at rest as in section 6.1). Phase 1 applies the open-loop control for the
// target; at its t_f the LQR of eq. (6.3), with the target's u_f and G, takes over and holds.
//
//   mode: online  plan (plan_time_optimal) and design (LQR) for the exact target at start-up;
//                 the wall-clock planning time is measured and reported as an event.
//   mode: table   the memo's: coarse regions from precomputed table files (sections 6.2-6.3).
//   planner: fast (default) | memo   the planning method (PlannerOptions::method); online mode
//                 plans when the run starts, table mode when it builds absent tables.
//
// Events: `planning` (step 0: how the plan was made, its t_f and the planning time), `phase`
// (the step phase 2 takes over), `saturation` (first clamp of each motor in phase 2).
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "cosim/core/require_finite.hpp"
#include "cosim/service_registry/service_entries.hpp"
#include "online_plan_source.hpp"
#include "tendon_controller_settings.hpp"
#include "tendon_table_settings.hpp"
#include "tendon_target_settings.hpp"
#include "two_phase_events.hpp"
#include "two_phase_supervisor.hpp"

namespace {

struct Controller {
  std::unique_ptr<cosim::TwoPhaseSupervisor> supervisor;
  std::string planning_event;
  cosim::TwoPhaseEvents events{"first time"};
};

std::shared_ptr<const cosim::TwoPhasePlanSource> make_source(const cosim::Settings& s,
                                                             const std::string& mode,
                                                             const cosim::TendonLqrOptions& lqr,
                                                             double u_max, std::string& note) {
  cosim::PlannerOptions po;
  po.u_max = u_max;
  po.method = cosim::tendon_planner_method_from(s);
  if (mode == "online") return std::make_shared<cosim::OnlinePlanSource>(po, lqr);
  if (mode == "table") {
    // The memo's tables: files made by `tendon_design`, or built now for the partition of
    // figure 6-4 (as read in workspace_partition.hpp) when no file is given.
    return cosim::table_plan_source_from(s, po, lqr, note);
  }
  s.fail("mode", "unknown mode '" + mode + "' (known: online, table)");
}

void configure(cosim::ParticipantRuntime& rt) {
  const cosim::Settings& s = rt.settings();
  const std::string mode = s.get_string("mode", "online");
  const cosim::TendonLqrOptions lqr = cosim::tendon_lqr_options_from(s);
  const double u_max = cosim::tendon_u_max_from(s);
  if (!s.has("target")) s.fail("target", "missing: the set-point {alpha, beta, psi} (deg)");
  const cosim::TendonJointSetpoint target = cosim::tendon_target_from(s.child("target"));

  auto c = std::make_shared<Controller>();
  std::string note;
  c->supervisor =
      std::make_unique<cosim::TwoPhaseSupervisor>(make_source(s, mode, lqr, u_max, note), u_max);
  // The set-point command of section 6.4, issued at t = 0.
  const cosim::TwoPhasePlan* plan = nullptr;
  try {
    plan = &c->supervisor->command(target, 0);
  } catch (const std::exception& e) {
    // Name the component that is out of eq. (6.1)'s range when there is one.
    const cosim::TendonPolarSetpoint p = cosim::to_polar(target);
    std::string key = "target";
    if (s.has("target.alpha") && p.alpha > std::numbers::pi / 4 + 1e-9) key = "target.alpha";
    if (s.has("target.psi") && std::abs(p.psi) > std::numbers::pi / 4 + 1e-9) key = "target.psi";
    s.fail(key, std::string("cannot move there: ") + e.what());
  }
  char ev[600];
  std::snprintf(ev, sizeof(ev),
                "%s mode: t_f = %.3f s (%zu cells of %.0f ms), planning %.1f ms; %s; u_f = "
                "[%.4f, %.4f, %.4f, %.4f] A",
                mode.c_str(), plan->profile.t_f(), plan->profile.cells.size(),
                plan->profile.dt * 1e3, plan->planning_s * 1e3, plan->source.c_str(), plan->u_f.I1,
                plan->u_f.I2, plan->u_f.I3, plan->u_f.I4);
  c->planning_event = ev + note;
  std::fprintf(stderr, "controller: target theta = %.4f, phi = %.4f, psi = %.4f rad; %s\n",
               target.theta, target.phi, target.psi, ev);

  // State handover (live swap / failover): phase, command time, cell and target as the
  // supervisor's versioned blob; an incoming instance continues the same move.
  rt.on_state([c] { return c->supervisor->export_state(); },
              [c](const std::vector<std::uint8_t>& b) { c->supervisor->import_state(b); },
              cosim::TwoPhaseSupervisor::kStateVersion);
  auto& state = rt.input<cosim::TendonArmState>("state");
  auto& command = rt.output<cosim::TendonArmCommand>("command");
  rt.on_outputs([c, &rt, &state, &command](const cosim::StepContext& ctx) {
    if (ctx.step == 0) rt.report_event(0, "planning", c->planning_event);
    const cosim::TendonArmState& m = state.at(ctx.step);
    cosim::require_finite(m, "state", ctx.step);
    const cosim::TendonState x{m.theta, m.phi, m.psi, m.theta_dot, m.phi_dot, m.psi_dot};
    const cosim::TwoPhaseOutput out = c->supervisor->step(ctx.t_ns, x);
    c->events.after_step(rt, ctx, out, *c->supervisor, m);
    command.publish(ctx, {out.u.I1, out.u.I2, out.u.I3, out.u.I4});
  });
}

}  // namespace

namespace cosim::services {

const ServiceEntry& tendon_two_phase() {
  static const ServiceEntry entry{
      "tendon_two_phase",
      "tendon_two_phase: AI Memo 617 chapter 6 two-phase controller (open loop, then LQR)",
      configure};
  return entry;
}

}  // namespace cosim::services
