#pragma once
// One generic channel participant per wire type: a sensor (state -> measurement) or an actuator
// (command -> command) with every impairment of cosim/core/channel_settings.hpp. Per step k:
//
//   sensor:    v_k = x(t_k - f) (the part the producer sent for this channel's lag f = delay mod
//              h, see SampleHeader; x(t_k) when f = 0) -> delay line of floor(delay / h) steps
//              -> the sample of step k, x(t_k - delay) (x(0) while t_k < delay)
//   actuator:  the command of step k
//   both:      -> bias, noise, quantization, saturation (ValueShaper) -> its fate
//              (DeliverySchedule: jitter, loss, late) -> the consumer's view (ImpairedLink)
//   output:    the value at t_k; an actuator adds the switches inside the step as sub-step parts,
//              which the plant integrates piecewise
//   draws:     the fate of sample k (ChannelDraw), recorded as NAME.draws.csv
//
// With no impairment set the output of step k is the input of step k, bit for bit.
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "cosim/core/channel_settings.hpp"
#include "cosim/core/participant_runtime.hpp"
#include "cosim/core/record_fields.hpp"
#include "cosim/core/require_finite.hpp"
#include "delay_line.hpp"
#include "delivery_schedule.hpp"
#include "impaired_link.hpp"
#include "value_shaper.hpp"

namespace cosim {

template <class In, class Out>
struct ChannelDefinition {
  ChannelKind kind = ChannelKind::sensor;
  std::string input_port;
  std::string output_port;
  std::vector<std::string> noise_fields;  // what a scalar noise_std applies to
  std::function<Out(const In&)> convert;
  // Runs on the value the consumer sees at t_k, before it is published (e.g. the tendon
  // sensor's backward-difference velocities).
  std::function<void(Out&, const StepContext&)> finish;
};

inline ChannelDraw to_draw(const SampleFate& f) {
  return {to_seconds(f.sampled_at_ns), to_seconds(f.delay_ns), to_seconds(f.jitter_ns),
          to_seconds(f.arrival_ns),    f.lost ? 1.0 : 0.0,     f.superseded ? 1.0 : 0.0,
          f.late ? 1.0 : 0.0};
}

template <class In, class Out>
void configure_channel(ParticipantRuntime& rt, ChannelDefinition<In, Out> def) {
  const ChannelSettings c = parse_channel_settings(rt.settings(), rt.scenario(),
                                                   channel_fields<Out>(def.noise_fields), def.kind);
  const SimTimeNs h = rt.config().step_ns;
  struct State {
    ChannelSettings settings;
    ChannelDefinition<In, Out> def;
    SimTimeNs lag_ns;
    DelayLine<Out> line;
    ValueShaper shaper;
    DeliverySchedule schedule;
    ImpairedLink<Out> link;
    std::string source;
  };
  const bool sensor = def.kind == ChannelKind::sensor;
  const SimTimeNs lag = sensor ? sensor_sampling_lag(c, h) : 0;
  const auto steps_back = static_cast<std::size_t>(sensor ? c.delay_ns / h : 0);
  const auto capacity = static_cast<std::size_t>(c.buffer_ns / h) + 1;
  auto st = std::make_shared<State>(
      State{c, def, lag, DelayLine<Out>(steps_back, capacity),
            ValueShaper(c, rt.config().seed, rt.name()),
            DeliverySchedule(c, def.kind, h, rt.config().seed, rt.name()), ImpairedLink<Out>{},
            rt.self().find_input(def.input_port)->signal()});
  auto& in = rt.input<In>(def.input_port);
  auto& out = rt.output<Out>(def.output_port);
  auto& draws = rt.output<ChannelDraw>("draws");
  rt.on_outputs([st, &in, &out, &draws](const StepContext& ctx) {
    const In* value = &in.at(ctx.step);
    if (st->lag_ns > 0) {  // the producer's part at t_k - lag
      value = nullptr;
      for (const auto& part : in.parts_at(ctx.step))
        if (part.header.offset_ns == -st->lag_ns) value = &part.value;
      if (!value)
        throw std::runtime_error(
            st->source + " sent no value at t_k - " + std::to_string(st->lag_ns) +
            " ns for this channel's delay of " + std::to_string(st->settings.delay_ns) +
            " ns: its service does not sample between steps (only plants do; use a delay that "
            "is a whole number of steps)");
    }
    require_finite(*value, "input " + st->source, ctx.step);
    Out sample = st->line.push(st->def.convert(*value));
    if (st->shaper.active()) {
      auto fields = RecordFields<Out>::values(sample);
      st->shaper.apply(fields);
      sample = RecordFields<Out>::from_values(fields);
    }
    const SampleFate fate = st->schedule.next();
    st->link.send(fate, sample, fate.lost ? Out{} : sample);
    auto w = st->link.window(ctx.t_ns, ctx.step_ns);
    if (st->def.finish) st->def.finish(w.at_start, ctx);
    if (st->def.kind == ChannelKind::actuator) {
      if (w.switches.size() + 1 > kMaxSampleParts)
        throw std::runtime_error(std::to_string(w.switches.size()) +
                                 " command switches fall inside this step, more than the " +
                                 std::to_string(kMaxSampleParts - 1) +
                                 " a sample carries (narrow the jitter or lengthen the step)");
      out.publish(ctx, w.at_start, w.switches);
    } else {
      out.publish(ctx, w.at_start);
    }
    draws.publish(ctx, to_draw(fate));
  });
}

}  // namespace cosim
