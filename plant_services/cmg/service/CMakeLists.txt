# The service (its entry, linked by its executable and by `cosim run --inproc`) and its executable.
add_library(cosim_service_cmg_plant STATIC cmg_plant_service.cpp)
target_link_libraries(cosim_service_cmg_plant PUBLIC cosim_service_entries
  PRIVATE cosim_cmg_model cosim_cvode_settings cosim_warnings)
add_executable(cmg_plant cmg_plant_main.cpp)
target_link_libraries(cmg_plant PRIVATE cosim_service_cmg_plant cosim_warnings)
