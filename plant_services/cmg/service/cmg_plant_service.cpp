// cmg_plant: the NASA CR-66904 control moment gyro and platform as a lock-step participant.
// Output `state` of step k is x(t_k); on update(k) the command and disturbance of step k are
// held over [t_k, t_k + h] and CVODE integrates eq. (23) (with eq. 20's disturbance torques).
// A command with sub-step parts (an actuator channel's delay) switches at their exact instants,
// and a delayed sensor's sampling instants are states of their own (step_segments.hpp): the step
// is integrated piecewise, and `state` of step k + 1 carries x(t_{k+1} - lag) for each lag.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "cmg_actuator_limits.hpp"
#include "cmg_model_factory.hpp"
#include "cmg_plant_stepper.hpp"
#include "cosim/core/record_fields.hpp"
#include "cosim/core/require_finite.hpp"
#include "cosim/service_registry/service_entries.hpp"
#include "cvode_settings_from.hpp"
#include "step_segments.hpp"

namespace {

using cosim::CmgCommand;
using cosim::CmgDisturbance;
using cosim::CmgState;

CmgState initial_state_from(const cosim::Settings& s) {
  CmgState x;
  const auto known = cosim::RecordFields<CmgState>::names();
  const cosim::Settings init = s.child("initial_state");
  for (const auto& key : init.keys())
    if (std::find(known.begin(), known.end(), key) == known.end())
      init.fail(key, "is not a CMG state field (theta_x, theta_x_dot, ..., theta3_dot)");
#define COSIM_READ_FIELD(f) x.f = init.get_double(#f, 0.0);
  COSIM_CMG_STATE_FIELDS(COSIM_READ_FIELD)
#undef COSIM_READ_FIELD
  return x;
}

struct PlantState {
  cosim::CmgPlantStepper stepper;
  CmgState x;
  bool limits_on = true;
  cosim::CmgActuatorLimits limits;
  cosim::CmgSaturation saturation;       // of the step being integrated
  cosim::CmgSaturation ever_saturated;   // for the log: first activation of each limit
  cosim::LaggedStates<CmgState> lagged;  // x(t_k - lag) for the consumers of `state`
};

cosim::CmgSaturation either(const cosim::CmgSaturation& a, const cosim::CmgSaturation& b) {
  return {a.u1 || b.u1, a.u2 || b.u2, a.u3 || b.u3, a.theta3_dot || b.theta3_dot};
}

cosim::CmgSaturationFlags to_flags(const cosim::CmgSaturation& s) {
  return {s.u1 ? 1.0 : 0.0, s.u2 ? 1.0 : 0.0, s.u3 ? 1.0 : 0.0, s.theta3_dot ? 1.0 : 0.0};
}

// "Reported when active": the first activation of each limit goes to the plant's log; every
// step's flags go to the `saturation` output (recorded, counted in the manifest's metrics).
void log_first_activations(PlantState& p, const cosim::StepContext& ctx,
                           cosim::ParticipantRuntime& rt) {
  auto report = [&](bool now, bool& seen, const char* what) {
    if (now && !seen) {
      seen = true;
      const std::string detail = std::string("actuator limit ") + what +
                                 " first active (t = " + std::to_string(ctx.t()) + " s)";
      std::fprintf(stderr, "plant: %s at step %lld\n", detail.c_str(),
                   static_cast<long long>(ctx.step));
      rt.report_event(ctx.step, "saturation", detail);
    }
  };
  report(p.saturation.u1, p.ever_saturated.u1, "|theta1_dot| <= 5 deg/s");
  report(p.saturation.u2, p.ever_saturated.u2, "|theta2_dot| <= 5 deg/s");
  report(p.saturation.u3, p.ever_saturated.u3, "|theta3_ddot| <= beta");
  report(p.saturation.theta3_dot, p.ever_saturated.theta3_dot, "|theta3_dot| <= 20 deg/s");
}

void configure(cosim::ParticipantRuntime& rt) {
  const cosim::Settings& s = rt.settings();
  const std::string model = s.get_string("model", "simplified");
  std::unique_ptr<cosim::CmgPlantModel> m;
  try {
    m = cosim::make_cmg_model(model, cosim::CmgParameters{});
  } catch (const std::invalid_argument& e) {
    s.fail("model", e.what());
  }
  auto plant = std::make_shared<PlantState>(PlantState{
      cosim::CmgPlantStepper(std::move(m), cosim::cvode_settings_from(s, cosim::CvodeSettings{})),
      initial_state_from(s),
      s.get_bool("limits", true),
      cosim::CmgActuatorLimits{},
      {},
      {},
      cosim::LaggedStates<CmgState>(rt.sample_lags("state"), initial_state_from(s))});
  auto& command = rt.input<CmgCommand>("command");
  auto& disturbance = rt.input<CmgDisturbance>("disturbance");
  auto& state = rt.output<CmgState>("state");
  auto& saturation = rt.output<cosim::CmgSaturationFlags>("saturation");
  const std::string command_source = rt.self().find_input("command")->signal();
  // Outputs of step k: x(t_k) and the limits that were active over step k-1 (none at step 0).
  rt.on_outputs([plant, &state, &saturation](const cosim::StepContext& ctx) {
    state.publish(ctx, plant->x, plant->lagged.parts());
    saturation.publish(ctx, to_flags(plant->saturation));
  });
  rt.on_update([plant, &rt, &command, &disturbance, command_source](const cosim::StepContext& ctx) {
    const auto& parts = command.parts_at(ctx.step);
    for (const auto& part : parts)
      cosim::require_finite(part.value, "command " + command_source, ctx.step);
    const CmgDisturbance d = disturbance.wired() ? disturbance.at(ctx.step) : CmgDisturbance{};
    cosim::require_finite(d, "disturbance", ctx.step);
    plant->saturation = {};
    for (const auto& seg :
         cosim::split_step(ctx.step_ns, cosim::switch_offsets(parts), plant->lagged.lags())) {
      const CmgCommand& u = parts[seg.input].value;
      const double h = cosim::to_seconds(seg.end_ns - seg.begin_ns);
      CmgCommand applied = u;
      if (plant->limits_on) {
        const auto limited = plant->limits.apply(plant->x, u, h);
        applied = limited.applied;
        plant->saturation = either(plant->saturation, limited.saturation);
      }
      plant->x =
          plant->stepper.step(plant->x, applied, d, cosim::to_seconds(ctx.t_ns + seg.begin_ns), h);
      plant->lagged.record(seg.sample, plant->x);
    }
    if (plant->limits_on) log_first_activations(*plant, ctx, rt);
    cosim::require_finite(plant->x, "plant state at the end", ctx.step);
  });
}

}  // namespace

namespace cosim::services {

const ServiceEntry& cmg_plant() {
  static const ServiceEntry entry{
      "cmg_plant",
      "cmg_plant: NASA CR-66904 CMG + platform (simplified eq. 23, nonlinear eqs. "
      "110-112, gimbal_inertia eqs. 16-18), CVODE, actuator limits of "
      "section IV-D",
      configure};
  return entry;
}

}  // namespace cosim::services
