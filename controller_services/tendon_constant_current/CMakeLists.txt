# The service (its entry, linked by its executable and by `cosim run --inproc`) and its executable.
add_library(cosim_service_tendon_constant_current STATIC tendon_constant_current_service.cpp)
target_link_libraries(cosim_service_tendon_constant_current PUBLIC cosim_service_entries
  PRIVATE cosim_warnings)
add_executable(tendon_constant_current tendon_constant_current_main.cpp)
target_link_libraries(tendon_constant_current PRIVATE cosim_service_tendon_constant_current
  cosim_warnings)
