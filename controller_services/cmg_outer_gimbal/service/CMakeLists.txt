# The service (its entry, linked by its executable and by `cosim run --inproc`) and its executable.
add_library(cosim_service_cmg_outer_gimbal STATIC cmg_outer_gimbal_service.cpp)
target_link_libraries(cosim_service_cmg_outer_gimbal PUBLIC cosim_service_entries
  PRIVATE cosim_cmg_outer_gimbal_law cosim_cmg_law_service cosim_warnings)
add_executable(cmg_outer_gimbal cmg_outer_gimbal_main.cpp)
target_link_libraries(cmg_outer_gimbal PRIVATE cosim_service_cmg_outer_gimbal cosim_warnings)
