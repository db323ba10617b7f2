# The planner as a process of its own (issue 18): a TendonPlan per target on an event port.
add_library(cosim_service_tendon_planner STATIC tendon_planner_service.cpp)
target_link_libraries(cosim_service_tendon_planner PUBLIC cosim_service_entries
  PRIVATE cosim_tendon_two_phase cosim_tendon_target_settings cosim_tendon_table_settings
  cosim_tendon_planner cosim_warnings)
add_executable(tendon_planner tendon_planner_main.cpp)
target_link_libraries(tendon_planner PRIVATE cosim_service_tendon_planner cosim_warnings)
