# The `target` setting reader, shared with the orchestrator's tendon run metrics, and the
# settings every tendon controller service reads alike (u_max, k, rho, planner).
add_library(cosim_tendon_target_settings tendon_target_settings.cpp
  tendon_controller_settings.cpp)
target_include_directories(cosim_tendon_target_settings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_tendon_target_settings PUBLIC cosim_core cosim_tendon_lqr
                                                   cosim_tendon_planner PRIVATE cosim_warnings)
# The memo's tables as the table-planning services read them (table, gain_table).
add_library(cosim_tendon_table_settings STATIC tendon_table_settings.cpp)
target_include_directories(cosim_tendon_table_settings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_tendon_table_settings PUBLIC cosim_core cosim_tendon_two_phase
  PRIVATE cosim_warnings)
# The phase and saturation events of the services that run a TwoPhaseSupervisor.
add_library(cosim_two_phase_events STATIC two_phase_events.cpp)
target_include_directories(cosim_two_phase_events PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_two_phase_events PUBLIC cosim_participant cosim_tendon_two_phase
  PRIVATE cosim_warnings)
# The service (its entry, linked by its executable and by `cosim run --inproc`) and its executable.
add_library(cosim_service_tendon_two_phase STATIC tendon_two_phase_service.cpp)
target_link_libraries(cosim_service_tendon_two_phase PUBLIC cosim_service_entries
  PRIVATE cosim_tendon_two_phase cosim_tendon_target_settings cosim_tendon_table_settings
  cosim_two_phase_events cosim_warnings)
add_executable(tendon_two_phase tendon_two_phase_main.cpp)
target_link_libraries(tendon_two_phase PRIVATE cosim_service_tendon_two_phase cosim_warnings)
