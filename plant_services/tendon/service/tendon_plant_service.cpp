// tendon_plant: the MIT AI Memo 617 tendon arm as a lock-step participant (its quick response
// table of the model alone, --simulate, is in tendon_plant_main.cpp).
//
// Output `state` of step k is x(t_k); `outputs` of step k are the tensions, motor angles and
// wrapping case at x(t_k) under the command held over step k-1 (zero command at step 0).
// update(k) integrates [t_k, t_k + h] with the command of step k held; a command with sub-step
// parts (an actuator channel's delay) switches at their exact instants, and a delayed sensor's
// sampling instants are states of their own (step_segments.hpp): the step is integrated
// piecewise, and `state` of step k + 1 carries x(t_{k+1} - lag) for each lag. A domain violation
// (|theta| or |phi| >= pi/2, a tendon that would have to push) stops the run with the values
// (`on_domain_violation: stop`, default) or is logged with its step and values (`continue`).
#include <cstdio>
#include <memory>
#include <optional>

#include "cosim/core/require_finite.hpp"
#include "cosim/service_registry/service_entries.hpp"
#include "step_segments.hpp"
#include "tendon_plant_stepper.hpp"
#include "tendon_settings.hpp"

namespace {

using cosim::TendonArmCommand;
using cosim::TendonArmOutputs;
using cosim::TendonArmState;

TendonArmState to_wire(const cosim::TendonState& x) {
  return {x.theta, x.phi, x.psi, x.theta_dot, x.phi_dot, x.psi_dot};
}

TendonArmOutputs to_wire(const cosim::TendonOutputs& o) {
  using W = cosim::TendonWrapping;
  const bool pair12 = o.wrapping == W::kBothWrapped || o.wrapping == W::kPair34Unwrapped;
  const bool pair34 = o.wrapping == W::kBothWrapped || o.wrapping == W::kPair12Unwrapped;
  const bool modelled = o.wrapping != W::kNotModelled;
  return {o.F[0],
          o.F[1],
          o.F[2],
          o.F[3],
          o.gamma[0],
          o.gamma[1],
          o.gamma[2],
          o.gamma[3],
          modelled && pair12 ? 1.0 : 0.0,
          modelled && pair34 ? 1.0 : 0.0};
}

cosim::TendonCommand from_wire(const TendonArmCommand& u) { return {u.I1, u.I2, u.I3, u.I4}; }

struct Plant {
  std::unique_ptr<cosim::TendonModel> model;
  std::unique_ptr<cosim::TendonPlantStepper> stepper;
  cosim::TendonState x;
  cosim::TendonOutputs outputs;
  long long violation_steps = 0;
  // x(t_k - lag) for the consumers of `state`
  cosim::LaggedStates<TendonArmState> lagged{{}, {}};
};

void configure(cosim::ParticipantRuntime& rt) {
  const cosim::Settings& s = rt.settings();
  auto plant = std::make_shared<Plant>();
  plant->model = cosim::tendon_model_from(s);
  plant->stepper = std::make_unique<cosim::TendonPlantStepper>(
      *plant->model, cosim::tendon_cvode_from(s), cosim::tendon_policy_from(s));
  plant->x = cosim::tendon_initial_state_from(s);
  plant->outputs = plant->model->outputs(plant->x, cosim::TendonCommand{});
  plant->lagged = cosim::LaggedStates<TendonArmState>(rt.sample_lags("state"), to_wire(plant->x));
  auto& command = rt.input<TendonArmCommand>("command");
  auto& state = rt.output<TendonArmState>("state");
  auto& outputs = rt.output<TendonArmOutputs>("outputs");
  const std::string source = rt.self().find_input("command")->signal();
  rt.on_outputs([plant, &state, &outputs](const cosim::StepContext& ctx) {
    state.publish(ctx, to_wire(plant->x), plant->lagged.parts());
    outputs.publish(ctx, to_wire(plant->outputs));
  });
  rt.on_update([plant, &rt, &command, source](const cosim::StepContext& ctx) {
    const auto& parts = command.parts_at(ctx.step);
    for (const auto& part : parts) cosim::require_finite(part.value, "command " + source, ctx.step);
    cosim::TendonStepResult r;
    r.state = plant->x;
    std::optional<cosim::TendonDomainViolation> violation;
    for (const auto& seg :
         cosim::split_step(ctx.step_ns, cosim::switch_offsets(parts), plant->lagged.lags())) {
      r = plant->stepper->step(r.state, from_wire(parts[seg.input].value),
                               cosim::to_seconds(ctx.t_ns + seg.begin_ns),
                               cosim::to_seconds(seg.end_ns - seg.begin_ns));
      if (r.violation && !violation) violation = r.violation;
      plant->lagged.record(seg.sample, to_wire(r.state));
    }
    r.violation = violation;
    plant->x = r.state;
    // A switch between the wrapped and unwrapped cases of appendix A is an event worth a line.
    if (r.outputs.wrapping != plant->outputs.wrapping) {
      const std::string detail = std::string(cosim::to_string(plant->outputs.wrapping)) + " -> " +
                                 std::string(cosim::to_string(r.outputs.wrapping)) +
                                 " (t = " + std::to_string(ctx.t() + ctx.h()) + " s)";
      std::fprintf(stderr, "plant: tendon wrapping changed in step %lld: %s\n",
                   static_cast<long long>(ctx.step), detail.c_str());
      rt.report_event(ctx.step, "wrapping", detail);
    }
    plant->outputs = r.outputs;
    // Reported, not silent: the first violation with its values, then a count at the end.
    if (r.violation) {
      if (plant->violation_steps == 0)
        rt.report_event(
            ctx.step, "domain_violation",
            "continued past (on_domain_violation: continue): " + r.violation->description);
      if (plant->violation_steps++ == 0)
        std::fprintf(stderr,
                     "plant: domain violation in step %lld ([%.3f, %.3f] s), continuing as the "
                     "scenario says (on_domain_violation: continue): %s\n",
                     static_cast<long long>(ctx.step), ctx.t(), ctx.t() + ctx.h(),
                     r.violation->description.c_str());
    }
  });
  rt.on_finish([plant] {
    if (plant->violation_steps > 0)
      std::fprintf(stderr, "plant: domain violations in %lld steps in all\n",
                   static_cast<long long>(plant->violation_steps));
  });
}

}  // namespace

namespace cosim::services {

const ServiceEntry& tendon_plant() {
  static const ServiceEntry entry{
      "tendon_plant",
      "tendon_plant: MIT AI Memo 617 tendon arm (full / reduced model), CVODE. "
      "Run `tendon_plant --simulate --help` for a quick response table of the model alone",
      configure};
  return entry;
}

}  // namespace cosim::services
