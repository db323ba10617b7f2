// cosim_fmu: an FMI 2.0 co-simulation FMU as a lock-step participant (docs/fmu.md). Each port
// field is an FMU Real variable (`variables:`, default the field's name); `parameters:` are set
// before initialization. Like cmg_plant: outputs of step k are the FMU's outputs at t_k (read
// before the step's doStep: no direct feedthrough), and update(k) advances [t_k, t_k + h] with
// one fmi2DoStep per segment: the step is cut where an input's sub-step part takes effect and
// where a delayed consumer samples an output between steps (split_step), the inputs set to the
// parts in effect before each segment.
#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cosim/core/data_type_dispatch.hpp"
#include "cosim/core/fmu_settings.hpp"
#include "cosim/core/record_fields.hpp"
#include "cosim/service_registry/service_entries.hpp"
#include "fmu_instance.hpp"
#include "step_segments.hpp"

namespace {

using cosim::fmu::FmuInstance;

// One wired input: the values of each part of its sample of step k, from its offset on.
struct InputBinding {
  std::vector<fmi2ValueReference> vrs;
  std::function<std::vector<std::pair<cosim::SimTimeNs, std::vector<double>>>(cosim::StepIndex)>
      parts;
};

// One output: published in outputs(k); `record` keeps the value at a sampling instant that a
// consumer asked for (its sample of step k + 1 carries x(t_{k+1} - lag)).
struct OutputBinding {
  std::vector<fmi2ValueReference> vrs;
  std::vector<cosim::SimTimeNs> lags;
  std::function<void(const cosim::StepContext&, const std::vector<double>&)> publish;
  std::function<void(int sample, const std::vector<double>&)> record;
};

struct FmuParticipant {
  std::unique_ptr<FmuInstance> fmu;
  std::vector<InputBinding> inputs;
  std::vector<OutputBinding> outputs;
  std::vector<cosim::SimTimeNs> lags;  // all outputs' lags, ascending
};

void bind_outputs(cosim::ParticipantRuntime& rt, FmuParticipant& p) {
  const cosim::Settings& s = rt.settings();
  for (const auto& o : cosim::outputs_of(rt.service(), s)) {
    cosim::with_data_type(o.type, [&](auto tag) {
      using T = decltype(tag);
      using Fields = cosim::RecordFields<T>;
      auto& port = rt.output<T>(o.name);
      OutputBinding b;
      b.vrs = p.fmu->value_references(cosim::fmu_port_variables(s, o.name, Fields::names()));
      b.lags = rt.sample_lags(o.name);
      auto lagged = std::make_shared<cosim::LaggedStates<T>>(
          b.lags, Fields::from_values(p.fmu->get_real(b.vrs)));
      b.publish = [&port, lagged](const cosim::StepContext& ctx, const std::vector<double>& v) {
        port.publish(ctx, Fields::from_values(v), lagged->parts());
      };
      b.record = [lagged](int sample, const std::vector<double>& v) {
        lagged->record(sample, Fields::from_values(v));
      };
      p.lags.insert(p.lags.end(), b.lags.begin(), b.lags.end());
      p.outputs.push_back(std::move(b));
    });
  }
  std::sort(p.lags.begin(), p.lags.end());
  p.lags.erase(std::unique(p.lags.begin(), p.lags.end()), p.lags.end());
}

void bind_inputs(cosim::ParticipantRuntime& rt, FmuParticipant& p) {
  const cosim::Settings& s = rt.settings();
  for (const auto& i : rt.service().inputs) {
    cosim::with_data_type(i.type, [&](auto tag) {
      using T = decltype(tag);
      using Fields = cosim::RecordFields<T>;
      auto& port = rt.input<T>(i.name);
      if (!port.wired()) return;  // the FMU's start values stay
      InputBinding b;
      b.vrs = p.fmu->value_references(cosim::fmu_port_variables(s, i.name, Fields::names()));
      b.parts = [&port](cosim::StepIndex k) {
        std::vector<std::pair<cosim::SimTimeNs, std::vector<double>>> out;
        for (const auto& part : port.parts_at(k))
          out.emplace_back(part.header.part == 0 ? 0 : part.header.offset_ns,
                           Fields::values(part.value));
        return out;
      };
      p.inputs.push_back(std::move(b));
    });
  }
}

// The values of an input part in effect at `offset` (the last that starts at or before it).
const std::vector<double>& in_effect(
    const std::vector<std::pair<cosim::SimTimeNs, std::vector<double>>>& parts,
    cosim::SimTimeNs offset) {
  std::size_t i = 0;
  while (i + 1 < parts.size() && parts[i + 1].first <= offset) ++i;
  return parts[i].second;
}

void update(FmuParticipant& p, const cosim::StepContext& ctx) {
  std::vector<std::vector<std::pair<cosim::SimTimeNs, std::vector<double>>>> parts;
  std::vector<cosim::SimTimeNs> switches;
  for (const auto& in : p.inputs) {
    parts.push_back(in.parts(ctx.step));
    for (std::size_t j = 1; j < parts.back().size(); ++j) switches.push_back(parts.back()[j].first);
  }
  std::sort(switches.begin(), switches.end());
  switches.erase(std::unique(switches.begin(), switches.end()), switches.end());
  for (const auto& seg : cosim::split_step(ctx.step_ns, switches, p.lags)) {
    for (std::size_t i = 0; i < p.inputs.size(); ++i)
      p.fmu->set_real(p.inputs[i].vrs, in_effect(parts[i], seg.begin_ns));
    p.fmu->do_step(cosim::to_seconds(ctx.t_ns + seg.begin_ns),
                   cosim::to_seconds(seg.end_ns - seg.begin_ns));
    if (seg.sample < 0) continue;
    const cosim::SimTimeNs lag = p.lags[static_cast<std::size_t>(seg.sample)];
    for (auto& o : p.outputs) {
      const auto it = std::find(o.lags.begin(), o.lags.end(), lag);
      if (it != o.lags.end())
        o.record(static_cast<int>(it - o.lags.begin()), p.fmu->get_real(o.vrs));
    }
  }
}

void configure(cosim::ParticipantRuntime& rt) {
  const cosim::Settings& s = rt.settings();
  auto p = std::make_shared<FmuParticipant>();
  const std::string path = cosim::resolve_fmu_path(s, rt.scenario());
  p->fmu = std::make_unique<FmuInstance>(path, rt.self().name);
  for (const auto& [name, value] : cosim::fmu_parameters(s))
    p->fmu->set_real(p->fmu->value_references({name}), {value});
  p->fmu->setup_experiment(0.0);
  p->fmu->enter_initialization_mode();
  p->fmu->exit_initialization_mode();
  bind_outputs(rt, *p);
  bind_inputs(rt, *p);
  rt.on_outputs([p](const cosim::StepContext& ctx) {
    for (auto& o : p->outputs) o.publish(ctx, p->fmu->get_real(o.vrs));
  });
  rt.on_update([p](const cosim::StepContext& ctx) { update(*p, ctx); });
  // The FMU (its instance, library and unpacked directory) goes when the participant ends.
  rt.on_finish([p]() { p->fmu.reset(); });
}

}  // namespace

namespace cosim::services {

const ServiceEntry& fmu() {
  static const ServiceEntry entry{
      "fmu", "cosim_fmu: an FMI 2.0 co-simulation FMU stepped with fmi2DoStep", configure};
  return entry;
}

}  // namespace cosim::services
