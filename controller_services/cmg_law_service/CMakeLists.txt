# cosim_cmg_law_service: configure_cmg_law, the shape every CMG feedback-law service shares
# (measurement of step k in, command of step k out), for the services of cmg_time_optimal,
# cmg_outer_gimbal, cmg_time_energy and cmg_polar.
add_library(cosim_cmg_law_service INTERFACE)
target_include_directories(cosim_cmg_law_service INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
