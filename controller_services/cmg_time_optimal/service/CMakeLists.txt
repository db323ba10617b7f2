# The service (its entry, linked by its executable and by `cosim run --inproc`) and its executable.
add_library(cosim_service_cmg_time_optimal STATIC cmg_time_optimal_service.cpp)
target_link_libraries(cosim_service_cmg_time_optimal PUBLIC cosim_service_entries
  PRIVATE cosim_cmg_time_optimal_law cosim_cmg_law_service cosim_warnings)
add_executable(cmg_time_optimal cmg_time_optimal_main.cpp)
target_link_libraries(cmg_time_optimal PRIVATE cosim_service_cmg_time_optimal cosim_warnings)
