# The service (its entry, linked by its executable and by `cosim run --inproc`) and its executable.
add_library(cosim_service_tendon_lqr_regulator STATIC tendon_lqr_regulator_service.cpp)
target_link_libraries(cosim_service_tendon_lqr_regulator PUBLIC cosim_service_entries
  PRIVATE cosim_tendon_lqr cosim_warnings)
add_executable(tendon_lqr_regulator tendon_lqr_regulator_main.cpp)
target_link_libraries(tendon_lqr_regulator PRIVATE cosim_service_tendon_lqr_regulator
  cosim_warnings)
