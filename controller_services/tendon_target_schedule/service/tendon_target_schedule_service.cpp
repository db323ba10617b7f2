// tendon_target_schedule: set-point commands at given times (issue 18), on the event port
// `target`: `schedule: [{at: 0s, alpha: 30, beta: 45, psi: 0}, {at: 1.5s, ...}]` (degrees, or
// theta/phi/psi in radians). Each target goes out at the first step at or after its `at`, with
// the promise of the next one's step, so the port sends nothing in between (TargetSchedule).
#include <memory>
#include <string>
#include <vector>

#include "cosim/service_registry/service_entries.hpp"
#include "target_schedule.hpp"
#include "tendon_target_settings.hpp"

namespace {

void configure(cosim::ParticipantRuntime& rt) {
  // Its keys, times and order were checked with the scenario (check_target_schedule in the
  // service catalog), as `cosim validate` does.
  const cosim::Settings& s = rt.settings();
  std::vector<cosim::ScheduledTarget> list;
  for (const cosim::Settings& e : s.child_list("schedule"))
    list.push_back({e.get_duration("at", 0), cosim::tendon_target_from(e)});
  std::shared_ptr<const cosim::TargetSchedule> schedule;
  try {
    schedule = std::make_shared<const cosim::TargetSchedule>(list, rt.config().step_ns);
  } catch (const std::invalid_argument& e) {
    s.fail("schedule", e.what());
  }
  rt.declare_memoryless();  // the schedule is a function of the step

  auto& target = rt.event_output<cosim::TendonTarget>("target");
  rt.on_outputs([schedule, &target](const cosim::StepContext& ctx) {
    const cosim::StepIndex next = schedule->next_after(ctx.step);
    if (const auto* e = schedule->at(ctx.step)) {
      target.publish(
          ctx, {static_cast<double>(e->id), e->target.theta, e->target.phi, e->target.psi}, next);
    } else if (target.promised() <= ctx.step) {
      target.promise(ctx, next);  // step 0 before a first target that comes later
    }
  });
}

}  // namespace

namespace cosim::services {

const ServiceEntry& tendon_target_schedule() {
  static const ServiceEntry entry{
      "tendon_target_schedule",
      "tendon_target_schedule: set-point commands at given times (TendonTarget events)", configure};
  return entry;
}

}  // namespace cosim::services
