# One executable per CMG feedback law: each is its own controller service.
foreach(pair "cmg_outer_gimbal;cosim_cmg_outer_gimbal_law" "cmg_time_energy;cosim_cmg_time_energy_law"
             "cmg_polar;cosim_cmg_polar_law")
  list(GET pair 0 exe)
  list(GET pair 1 lib)
  # The service (its entry, linked by its executable and by `cosim run --inproc`).
  add_library(cosim_service_${exe} STATIC ${exe}_service.cpp)
  target_include_directories(cosim_service_${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(cosim_service_${exe} PUBLIC cosim_service_entries
    PRIVATE ${lib} cosim_warnings)
  add_executable(${exe} ${exe}_main.cpp)
  target_link_libraries(${exe} PRIVATE cosim_service_${exe} cosim_warnings)
endforeach()
