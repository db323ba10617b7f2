#pragma once
// A channel participant: y[k] = u[k - d] through a DelayLine (exact, deterministic, counted in
// steps). The sensor (state -> measurement) and the actuator (command -> command) are two
// instantiations; `convert` maps the input type to the output type.
#include <cmath>
#include <memory>
#include <stdexcept>

#include "cosim/core/participant_runtime.hpp"
#include "delay_line.hpp"

namespace cosim {

template <class In, class Out, class Convert>
void configure_delay_channel(ParticipantRuntime& rt, const std::string& input_port,
                             const std::string& output_port, Convert convert) {
  const Settings& s = rt.settings();
  const std::int64_t delay = s.get_int("delay_steps", 0);
  const std::int64_t capacity = s.get_int("buffer_steps", 1024);
  if (delay < 0) s.fail("delay_steps", "must be >= 0, got " + std::to_string(delay));
  if (capacity < 1) s.fail("buffer_steps", "must be >= 1, got " + std::to_string(capacity));
  if (delay > capacity)
    s.fail("delay_steps",
           "= " + std::to_string(delay) + " is longer than the channel's buffer of " +
               std::to_string(capacity) + " steps (raise buffer_steps or shorten the delay)");
  auto line = std::make_shared<DelayLine<In>>(static_cast<std::size_t>(delay),
                                              static_cast<std::size_t>(capacity));
  auto& in = rt.input<In>(input_port);
  auto& out = rt.output<Out>(output_port);
  rt.on_outputs([line, &in, &out, convert](const StepContext& ctx) {
    out.publish(ctx, convert(line->push(in.at(ctx.step))));
  });
}

}  // namespace cosim
