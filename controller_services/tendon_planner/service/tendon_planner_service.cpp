// tendon_planner: the time-optimal planner of AI Memo 617 as a process of its own (issue 18),
// the memo's own split of a slow planner feeding a fast regulator (section 6.1). For each
// target it plans, from the arm's state when the target arrives, the open-loop control of phase
// 1 (chapters 3-4, OnlinePlanSource::plan_from) and the LQR of phase 2 at the target (chapter
// 5), and sends both as one TendonPlan on its event port `plan` (plan_message.hpp).
//
//   planner: fast (default) | memo   plan each target online with that method (PlannerOptions)
//   planner: table   the memo's own scheme (sections 6.2-6.4): the region centre's open loop and
//                    gain from tables (`table`, `gain_table` files from `tendon_design`, or built
//                    at start), u_f for the exact target. The tables hold moves from upright rest
//                    only, so a target arriving when the arm is elsewhere is refused
//                    (TablePlanSource::plan_from).
//
//   input  state   the arm's state (feedthrough: the plan starts from state(k))
//   input  target  optional TendonTarget events (tendon_target_schedule); without it, the
//                  `target` setting is planned at step 0
//   output plan    a TendonPlan per target, `planning_delay` after it arrived (rounded up to
//                  whole steps): the executor holds its current target meanwhile
//
// The plan is computed when the target arrives, from that step's state, and held back for the
// delay (PlanQueue), so planning latency is studied deterministically; the wall-clock planning
// time of each plan is an event of the run (`planning`), never part of the recording. Between
// plans the port sends nothing: its promise is the earlier of the next plan due and its target
// input's own promise. A target it cannot plan (outside eq. 6.1, a plan longer than the
// TendonPlan bound) is refused with a `plan_refused` event and no plan: the executor keeps
// holding where it was.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cosim/core/require_finite.hpp"
#include "cosim/service_registry/service_entries.hpp"
#include "online_plan_source.hpp"
#include "plan_message.hpp"
#include "plan_queue.hpp"
#include "tendon_controller_settings.hpp"
#include "tendon_table_settings.hpp"
#include "tendon_target_settings.hpp"

namespace {

struct Planner {
  std::unique_ptr<cosim::OnlinePlanSource> online;      // planner: fast | memo
  std::shared_ptr<const cosim::TablePlanSource> table;  // planner: table
  std::string table_note;                               // how the tables were made (first event)
  cosim::PlanQueue<cosim::TendonPlan> queue{0};
  std::optional<cosim::TendonJointSetpoint> own_target;  // the setting, without a target input
  std::int64_t plans = 0;

  cosim::TwoPhasePlan plan_from(const cosim::TendonState& x0,
                                const cosim::TendonJointSetpoint& target) const {
    return table ? table->plan_from(x0, target) : online->plan_from(x0, target);
  }
};

void configure(cosim::ParticipantRuntime& rt) {
  const cosim::Settings& s = rt.settings();
  cosim::PlannerOptions po;
  po.u_max = cosim::tendon_u_max_from(s);
  const bool from_tables = s.get_string("planner", "fast") == "table";
  if (!from_tables) po.method = cosim::tendon_planner_method_from(s, ", table");
  const cosim::TendonLqrOptions lqr = cosim::tendon_lqr_options_from(s);
  const cosim::SimTimeNs delay_ns = s.get_duration("planning_delay", 0);
  if (delay_ns < 0) s.fail("planning_delay", "must be >= 0");
  const cosim::SimTimeNs step_ns = rt.config().step_ns;
  const cosim::StepIndex delay_steps = (delay_ns + step_ns - 1) / step_ns;
  // `promise: step` (for measurements, cosim bench): promise only the next step, so the port
  // sends a promise-only sample every step, as a producer that cannot see ahead would.
  const bool promise_ahead = s.get_string("promise", "ahead") == "ahead";

  auto p = std::make_shared<Planner>();
  if (from_tables) {
    p->table = cosim::table_plan_source_from(s, po, lqr, p->table_note);
    std::fprintf(stderr, "planner: planning from the memo's tables%s\n", p->table_note.c_str());
  } else {
    p->online = std::make_unique<cosim::OnlinePlanSource>(po, lqr);
  }
  p->queue = cosim::PlanQueue<cosim::TendonPlan>(delay_steps);
  const cosim::InputWire* target_wire = rt.self().find_input("target");
  if (!target_wire) {
    if (!s.has("target"))
      s.fail("target", "missing: wire a `target` input or give the set-point {alpha, beta, psi}");
    p->own_target = cosim::tendon_target_from(s.child("target"));
  } else if (s.has("target")) {
    s.fail("target", "give either a `target` input or a `target` setting, not both");
  }
  // A shadowing standby got the same states and targets and planned each itself: a swap or a
  // failover has nothing to hand over (docs/planner.md).
  rt.declare_memoryless();

  auto& state = rt.input<cosim::TendonArmState>("state");
  auto& target = rt.event_input<cosim::TendonTarget>("target");
  auto& plan = rt.event_output<cosim::TendonPlan>("plan");
  rt.on_outputs([p, &rt, &state, &target, &plan, target_wire,
                 promise_ahead](const cosim::StepContext& ctx) {
    const cosim::StepIndex k = ctx.step;
    // A request: the own target at step 0, or a target event arriving at k.
    std::optional<cosim::TendonJointSetpoint> request;
    std::int64_t target_id = 0;
    if (!target_wire && k == 0) request = p->own_target;
    if (target_wire && target.changed(k)) {
      const cosim::TendonTarget& t = *target.latest(k);
      request = cosim::TendonJointSetpoint{t.theta, t.phi, t.psi};
      target_id = static_cast<std::int64_t>(t.target_id);
    }
    if (request) {
      const cosim::TendonArmState& m = state.at(k);
      cosim::require_finite(m, "state", k);
      const cosim::TendonState x0{m.theta, m.phi, m.psi, m.theta_dot, m.phi_dot, m.psi_dot};
      try {
        const cosim::TwoPhasePlan made = p->plan_from(x0, *request);
        const cosim::PlanStamp stamp{p->plans + 1, target_id, k, k + p->queue.delay_steps()};
        cosim::TendonPlan msg = cosim::to_message(made, stamp);  // throws past the bound
        ++p->plans;
        p->queue.add(k, std::move(msg));
        char ev[700];
        std::snprintf(ev, sizeof(ev),
                      "plan %lld for target %lld from the state at t = %.3f s: t_f = %.3f s (%zu "
                      "cells), out at step %lld; planning %.1f ms (wall clock); %s",
                      static_cast<long long>(stamp.plan_id), static_cast<long long>(target_id),
                      ctx.t(), made.profile.t_f(), made.profile.cells.size(),
                      static_cast<long long>(stamp.start_step), made.planning_s * 1e3,
                      made.source.c_str());
        rt.report_event(k, "planning", ev + (p->plans == 1 ? p->table_note : std::string()));
      } catch (const std::exception& e) {
        rt.report_event(k, "plan_refused",
                        "target " + std::to_string(target_id) +
                            " at t = " + std::to_string(ctx.t()) + " s: " + e.what() +
                            "; the executor keeps its current target");
      }
    }
    const cosim::StepIndex target_promise = !promise_ahead ? k + 1
                                            : target_wire  ? target.promised(k)
                                                           : cosim::protocol::kNoMoreEvents;
    if (p->queue.due(k)) {
      const cosim::TendonPlan msg = p->queue.take();
      plan.publish(ctx, msg, p->queue.quiet_until(k, target_promise));
    } else if (plan.promised() <= k && promise_ahead) {
      // The last promise ends here: pass on what the target input now promises (or the next
      // plan due), so the port stays quiet without a sample per step.
      plan.promise(ctx, p->queue.quiet_until(k, target_promise));
    }
  });
}

}  // namespace

namespace cosim::services {

const ServiceEntry& tendon_planner() {
  static const ServiceEntry entry{
      "tendon_planner",
      "tendon_planner: AI Memo 617 time-optimal planner as a process (a TendonPlan per target)",
      configure};
  return entry;
}

}  // namespace cosim::services
