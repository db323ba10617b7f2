#pragma once
// The shared shape of every CMG feedback-law service: command of step k from the measurement
// of step k (direct feedthrough), with a clear error on a non-finite measurement.
#include <cmath>
#include <stdexcept>
#include <string>

#include "cosim/core/record_fields.hpp"
#include "cosim/core/service_main.hpp"

namespace cosim {

template <class Law>
void configure_cmg_law(ParticipantRuntime& rt, Law law) {
  auto& meas = rt.input<CmgMeasurement>("measurement");
  auto& cmd = rt.output<CmgCommand>("command");
  rt.on_outputs([law, &meas, &cmd](const StepContext& ctx) {
    const CmgMeasurement& m = meas.at(ctx.step);
    const auto values = RecordFields<CmgMeasurement>::values(m);
    const auto names = RecordFields<CmgMeasurement>::names();
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!std::isfinite(values[i]))
        throw std::domain_error("measurement of step " + std::to_string(ctx.step) + " has " +
                                names[i] + " = " + std::to_string(values[i]));
    cmd.publish(ctx, law(m));
  });
}

}  // namespace cosim
