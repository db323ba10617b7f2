// cmg_plant: the NASA CR-66904 control moment gyro and platform as a lock-step participant.
// Output `state` of step k is x(t_k); on update(k) the command and disturbance of step k are
// held over [t_k, t_k + h] and CVODE integrates eq. (23) (with eq. 20's disturbance torques).
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "cmg_plant_stepper.hpp"
#include "cosim/core/record_fields.hpp"
#include "cosim/core/service_main.hpp"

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

cosim::CvodeSettings cvode_from(const cosim::Settings& s) {
  cosim::CvodeSettings c;
  const cosim::Settings cv = s.child("cvode");
  c.rtol = cv.get_double("rtol", c.rtol);
  c.atol = cv.get_double("atol", c.atol);
  c.max_num_steps = cv.get_int("max_steps", c.max_num_steps);
  if (c.rtol <= 0 || c.atol <= 0) cv.fail("", "rtol and atol must be > 0");
  return c;
}

// A NaN or infinite command must stop the run with a message, not poison the state.
template <class T>
void require_finite(const T& v, const std::string& what, cosim::StepIndex k) {
  const auto names = cosim::RecordFields<T>::names();
  const auto values = cosim::RecordFields<T>::values(v);
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw std::domain_error(what + " of step " + std::to_string(k) + " has " + names[i] + " = " +
                              std::to_string(values[i]));
}

struct PlantState {
  cosim::CmgPlantStepper stepper;
  CmgState x;
};

void configure(cosim::ParticipantRuntime& rt) {
  const cosim::Settings& s = rt.settings();
  const std::string model = s.get_string("model", "simplified");
  if (model != "simplified")
    s.fail("model", "unknown CMG model '" + model + "' (known: simplified)");
  auto plant = std::make_shared<PlantState>(PlantState{
      cosim::CmgPlantStepper(cosim::CmgParameters{}, cvode_from(s)), initial_state_from(s)});
  auto& command = rt.input<CmgCommand>("command");
  auto& disturbance = rt.input<CmgDisturbance>("disturbance");
  auto& state = rt.output<CmgState>("state");
  const std::string command_source = rt.self().find_input("command")->signal();
  rt.on_outputs([plant, &state](const cosim::StepContext& ctx) { state.publish(ctx, plant->x); });
  rt.on_update([plant, &command, &disturbance, command_source](const cosim::StepContext& ctx) {
    const CmgCommand& u = command.at(ctx.step);
    require_finite(u, "command " + command_source, ctx.step);
    const CmgDisturbance d = disturbance.wired() ? disturbance.at(ctx.step) : CmgDisturbance{};
    require_finite(d, "disturbance", ctx.step);
    plant->x = plant->stepper.step(plant->x, u, d, ctx.t(), ctx.h());
    require_finite(plant->x, "plant state at the end", ctx.step);
  });
}

}  // namespace

int main(int argc, char** argv) {
  return cosim::service_main(argc, argv, "cmg_plant",
                             "cmg_plant: NASA CR-66904 CMG + platform, eq. (23), CVODE", configure);
}
