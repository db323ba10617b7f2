# The service (its entry, linked by its executable and by `cosim run --inproc`) and its executable.
add_library(cosim_service_cmg_polar STATIC cmg_polar_service.cpp)
target_link_libraries(cosim_service_cmg_polar PUBLIC cosim_service_entries
  PRIVATE cosim_cmg_polar_law cosim_cmg_law_service cosim_warnings)
add_executable(cmg_polar cmg_polar_main.cpp)
target_link_libraries(cmg_polar PRIVATE cosim_service_cmg_polar cosim_warnings)
