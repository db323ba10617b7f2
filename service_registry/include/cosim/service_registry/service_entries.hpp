#pragma once
// The entry of every service, one function each, defined in the service's *_service.cpp. Listed
// by hand (service_registry.cpp) rather than registered by static initialisers, which a linker
// drops from a static library when nothing refers to their object file.
#include "cosim/core/participant_runtime.hpp"
#include "cosim/core/service_entry.hpp"

namespace cosim::services {

const ServiceEntry& cmg_plant();
const ServiceEntry& cmg_sensor();
const ServiceEntry& cmg_actuator();
const ServiceEntry& cmg_time_optimal();
const ServiceEntry& cmg_outer_gimbal();
const ServiceEntry& cmg_time_energy();
const ServiceEntry& cmg_polar();
const ServiceEntry& cmg_disturbance();
const ServiceEntry& tendon_plant();
const ServiceEntry& tendon_constant_current();
const ServiceEntry& tendon_lqr_regulator();
const ServiceEntry& tendon_two_phase();
const ServiceEntry& tendon_planner();
const ServiceEntry& tendon_plan_executor();
const ServiceEntry& tendon_target_schedule();
const ServiceEntry& tendon_sensor();
const ServiceEntry& tendon_actuator();
const ServiceEntry& recorder();
const ServiceEntry& replay_source();
const ServiceEntry& fmu();

}  // namespace cosim::services
