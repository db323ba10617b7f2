// tendon_plant: the MIT AI Memo 617 tendon arm as a lock-step participant, and, with
// --simulate, a quick response table of the model alone for constant currents.
//
// Output `state` of step k is x(t_k); `outputs` of step k are the tensions, motor angles and
// wrapping case at x(t_k) under the command held over step k-1 (zero command at step 0).
// update(k) integrates [t_k, t_k + h] with the command of step k held; a command with sub-step
// parts (an actuator channel's delay) switches at their exact instants, and a delayed sensor's
// sampling instants are states of their own (step_segments.hpp): the step is integrated
// piecewise, and `state` of step k + 1 carries x(t_{k+1} - lag) for each lag. A domain violation
// (|theta| or |phi| >= pi/2, a tendon that would have to push) stops the run with the values
// (`on_domain_violation: stop`, default) or is logged with its step and values (`continue`).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <sstream>

#include "cosim/core/require_finite.hpp"
#include "cosim/core/service_main.hpp"
#include "step_segments.hpp"
#include "tendon_plant_stepper.hpp"
#include "tendon_settings.hpp"
#include "tendon_simulation.hpp"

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

// tendon_plant --simulate: the model alone, for users checking a response quickly.
int simulate(int argc, char** argv) {
  CLI::App app{
      "tendon_plant --simulate: response of the tendon arm model to constant inputs, "
      "printed as a table (SI units: s, rad, rad/s, N)"};
  std::string model = "full", input = "current", policy = "continue";
  std::vector<double> currents = {0, 4, 0, 4};
  std::vector<double> x0 = {0, 0, 0, 0, 0, 0};
  double duration = 0.18, dt = 0.01;
  bool flag = true;
  app.add_flag("--simulate", flag, "simulate the model alone (this mode)");
  app.add_option("--model", model, "full | reduced")->capture_default_str();
  app.add_option("--input", input, "current | voltage (appendix F)")->capture_default_str();
  app.add_option("--currents", currents, "I1 I2 I3 I4 (A, or V with --input voltage)")
      ->expected(4)
      ->capture_default_str();
  app.add_option("--initial", x0, "theta phi psi theta_dot phi_dot psi_dot (rad, rad/s)")
      ->expected(6);
  app.add_option("--duration", duration, "seconds")->capture_default_str();
  app.add_option("--dt", dt, "sample interval, seconds")->capture_default_str();
  app.add_option("--on-domain-violation", policy, "stop | continue")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    std::ostringstream yaml;
    yaml << "{model: " << model << ", input: " << input << ", on_domain_violation: " << policy
         << "}";
    const cosim::Settings s(YAML::Load(yaml.str()), "--simulate", "tendon_plant");
    const auto m = cosim::tendon_model_from(s);
    const cosim::TendonState start{x0[0], x0[1], x0[2], x0[3], x0[4], x0[5]};
    const auto samples = cosim::simulate_constant(
        *m, start, {currents[0], currents[1], currents[2], currents[3]}, duration, dt,
        cosim::tendon_cvode_from(s), cosim::tendon_policy_from(s));
    std::printf("# %s model, %s inputs [%g, %g, %g, %g]\n", model.c_str(), input.c_str(),
                currents[0], currents[1], currents[2], currents[3]);
    std::printf("%8s %10s %10s %10s %10s %10s %10s %9s %9s %9s %9s\n", "t (s)", "theta", "phi",
                "psi", "theta_dot", "phi_dot", "psi_dot", "F1", "F2", "F3", "F4");
    for (const auto& smp : samples) {
      const auto& x = smp.state;
      const auto& F = smp.outputs.F;
      std::printf("%8.3f %10.5f %10.5f %10.5f %10.5f %10.5f %10.5f %9.3f %9.3f %9.3f %9.3f%s\n",
                  smp.t, x.theta, x.phi, x.psi, x.theta_dot, x.phi_dot, x.psi_dot, F[0], F[1], F[2],
                  F[3], smp.violation ? "  (domain violation)" : "");
    }
    for (const auto& smp : samples)
      if (smp.violation) {
        std::printf("# first domain violation at t = %.3f s: %s\n", smp.t,
                    smp.violation->description.c_str());
        break;
      }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tendon_plant --simulate: %s\n", e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--simulate") == 0) return simulate(argc, argv);
  return cosim::service_main(
      argc, argv, "tendon_plant",
      "tendon_plant: MIT AI Memo 617 tendon arm (full / reduced model), CVODE. "
      "Run `tendon_plant --simulate --help` for a quick response table of the model alone",
      configure);
}
