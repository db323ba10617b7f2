// cmg_linear_plant: the linearized platform of cmg_linear_model.hpp as a lock-step plant, in an
// executable of its own; its catalog entry is cmg_linear_plant.service.yaml beside it. A plant
// has no direct feedthrough: it publishes x(t_k) as its output of step k and integrates over
// [t_k, t_k + h] in update(k), with the command of step k.
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "cmg_linear_model.hpp"
#include "cosim/core/participant_runtime.hpp"
#include "cosim/core/require_finite.hpp"
#include "cosim/core/service_main.hpp"

namespace {

void configure(cosim::ParticipantRuntime& rt) {
  const cosim::Settings& s = rt.settings();
  auto x = std::make_shared<cosim::CmgState>();
  x->theta_x = s.get_double("initial_state.theta_x", 0.0);
  x->theta_y = s.get_double("initial_state.theta_y", 0.0);
  const cosim::CmgLinearModel model;
  auto& command = rt.input<cosim::CmgCommand>("command");
  auto& state = rt.output<cosim::CmgState>("state");
  rt.on_outputs([x, &state](const cosim::StepContext& ctx) { state.publish(ctx, *x); });
  rt.on_update([x, model, &command](const cosim::StepContext& ctx) {
    // A command that changes inside the step (a fractional actuator delay) would need one
    // segment per part (cmg_plant does it); this example takes whole-step commands only.
    if (command.parts_at(ctx.step).size() != 1)
      throw std::invalid_argument("cmg_linear_plant takes one command per step, not sub-steps");
    const cosim::CmgCommand& u = command.at(ctx.step);
    cosim::require_finite(u, "command", ctx.step);
    *x = model.step(*x, u, ctx.h());
  });
  // Its state is what a standby needs to take over: handed over as raw bytes.
  rt.on_state(
      [x] {
        const auto* p = reinterpret_cast<const std::uint8_t*>(x.get());
        return std::vector<std::uint8_t>(p, p + sizeof(cosim::CmgState));
      },
      [x](const std::vector<std::uint8_t>& b) {
        if (b.size() == sizeof(cosim::CmgState)) std::memcpy(x.get(), b.data(), b.size());
      },
      1);
}

}  // namespace

int main(int argc, char** argv) {
  static const cosim::ServiceEntry entry{
      "cmg_linear_plant", "cmg_linear_plant: the CMG platform linearized (SDK example)", configure};
  return cosim::service_main(argc, argv, entry);
}
