#pragma once
// The shared shape of every CMG feedback-law service: command of step k from the measurement
// of step k (direct feedthrough), with a clear error on a non-finite measurement.
#include "cosim/core/participant_runtime.hpp"
#include "cosim/core/require_finite.hpp"

namespace cosim {

template <class Law>
void configure_cmg_law(ParticipantRuntime& rt, Law law) {
  auto& meas = rt.input<CmgMeasurement>("measurement");
  auto& cmd = rt.output<CmgCommand>("command");
  // The laws are functions of the measurement of the step alone: a handover carries no state.
  rt.declare_memoryless();
  rt.on_outputs([law, &meas, &cmd](const StepContext& ctx) {
    const CmgMeasurement& m = meas.at(ctx.step);
    require_finite(m, "measurement", ctx.step);
    cmd.publish(ctx, law(m));
  });
}

}  // namespace cosim
