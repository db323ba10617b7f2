# The `target` setting reader, shared with the orchestrator's tendon run metrics.
add_library(cosim_tendon_target_settings tendon_target_settings.cpp)
target_include_directories(cosim_tendon_target_settings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_tendon_target_settings PUBLIC cosim_core cosim_tendon_lqr
                                                   PRIVATE cosim_warnings)
# The service (its entry, linked by its executable and by `cosim run --inproc`) and its executable.
add_library(cosim_service_tendon_two_phase STATIC tendon_two_phase_service.cpp)
target_link_libraries(cosim_service_tendon_two_phase PUBLIC cosim_service_entries
  PRIVATE cosim_tendon_two_phase cosim_tendon_target_settings cosim_warnings)
add_executable(tendon_two_phase tendon_two_phase_main.cpp)
target_link_libraries(tendon_two_phase PRIVATE cosim_service_tendon_two_phase cosim_warnings)
