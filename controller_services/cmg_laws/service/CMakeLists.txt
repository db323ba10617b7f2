# One executable per CMG feedback law: each is its own controller service.
foreach(pair "cmg_outer_gimbal;cosim_cmg_outer_gimbal_law" "cmg_time_energy;cosim_cmg_time_energy_law"
             "cmg_polar;cosim_cmg_polar_law")
  list(GET pair 0 exe)
  list(GET pair 1 lib)
  add_executable(${exe} ${exe}_main.cpp)
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${exe} PRIVATE ${lib} cosim_participant cosim_warnings)
endforeach()
