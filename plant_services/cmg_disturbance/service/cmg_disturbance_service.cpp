// cmg_disturbance: publishes the platform disturbance torque of each step (no inputs).
#include <stdexcept>

#include "../model/disturbance_schedule.hpp"
#include "cosim/service_registry/service_entries.hpp"

namespace {

cosim::DisturbanceSchedule schedule_from(const cosim::Settings& s) {
  using cosim::DisturbanceSchedule;
  DisturbanceSchedule d;
  try {
    if (s.has("preset")) d = DisturbanceSchedule::preset(s.get_string("preset", ""));
    if (s.has("kind")) d.kind = DisturbanceSchedule::parse_kind(s.get_string("kind", ""));
    if (s.has("axis")) d.axis = DisturbanceSchedule::parse_axis(s.get_string("axis", ""));
  } catch (const std::invalid_argument& e) {
    s.fail(s.has("kind") ? "kind" : s.has("axis") ? "axis" : "preset", e.what());
  }
  d.magnitude = s.get_double("magnitude", d.magnitude);
  d.slope = s.get_double("slope", d.slope);
  d.amplitude = s.get_double("amplitude", d.amplitude);
  d.omega = s.get_double("omega", d.omega);
  d.start = cosim::to_seconds(s.get_duration("start", 0));
  return d;
}

}  // namespace

namespace cosim::services {

const ServiceEntry& cmg_disturbance() {
  static const ServiceEntry entry{"cmg_disturbance",
                                  "cmg_disturbance: step/ramp/sine torques on the platform",
                                  [](cosim::ParticipantRuntime& rt) {
                                    const auto schedule = schedule_from(rt.settings());
                                    auto& out = rt.output<cosim::CmgDisturbance>("torque");
                                    rt.on_outputs([&out, schedule](const cosim::StepContext& ctx) {
                                      out.publish(ctx, schedule.at(ctx.t()));
                                    });
                                  }};
  return entry;
}

}  // namespace cosim::services
