# The services' entries (cosim/core/service_entry.hpp): the header every *_service.cpp defines
# its entry against, and the list of all of them that `cosim` links to run participants as
# threads (`cosim run --inproc`). Each service's code is compiled once, into its library
# cosim_service_NAME, which both its executable and this list link.
add_library(cosim_service_entries INTERFACE)
target_include_directories(cosim_service_entries INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cosim_service_entries INTERFACE cosim_participant)

add_library(cosim_service_registry service_registry.cpp)
target_link_libraries(cosim_service_registry
  PUBLIC cosim_service_entries
  PRIVATE cosim_service_cmg_plant cosim_service_cmg_sensor cosim_service_cmg_actuator
    cosim_service_cmg_time_optimal cosim_service_cmg_outer_gimbal cosim_service_cmg_time_energy
    cosim_service_cmg_polar cosim_service_cmg_disturbance cosim_service_tendon_plant
    cosim_service_tendon_constant_current cosim_service_tendon_lqr_regulator
    cosim_service_tendon_two_phase cosim_service_tendon_planner cosim_service_tendon_plan_executor
    cosim_service_tendon_target_schedule cosim_service_tendon_sensor cosim_service_tendon_actuator
    cosim_service_recorder cosim_service_replay_source cosim_service_fmu cosim_warnings)
