#include "cosim/service_registry/service_registry.hpp"

#include "cosim/service_registry/service_entries.hpp"

namespace cosim {

const std::vector<const ServiceEntry*>& linked_services() {
  static const std::vector<const ServiceEntry*> all = {&services::cmg_plant(),
                                                       &services::cmg_sensor(),
                                                       &services::cmg_actuator(),
                                                       &services::cmg_time_optimal(),
                                                       &services::cmg_outer_gimbal(),
                                                       &services::cmg_time_energy(),
                                                       &services::cmg_polar(),
                                                       &services::cmg_disturbance(),
                                                       &services::tendon_plant(),
                                                       &services::tendon_constant_current(),
                                                       &services::tendon_lqr_regulator(),
                                                       &services::tendon_two_phase(),
                                                       &services::tendon_planner(),
                                                       &services::tendon_plan_executor(),
                                                       &services::tendon_target_schedule(),
                                                       &services::tendon_sensor(),
                                                       &services::tendon_actuator(),
                                                       &services::recorder(),
                                                       &services::replay_source(),
                                                       &services::fmu()};
  return all;
}

const ServiceEntry* find_linked_service(const std::string& name) {
  for (const ServiceEntry* e : linked_services())
    if (e->name == name) return e;
  return nullptr;
}

}  // namespace cosim
