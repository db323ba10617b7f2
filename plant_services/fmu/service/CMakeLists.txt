# The service (its entry, linked by its executable and by `cosim run --inproc`) and its executable.
add_library(cosim_service_fmu STATIC fmu_service.cpp)
target_include_directories(cosim_service_fmu PRIVATE ${PROJECT_SOURCE_DIR}/plant_services/integrator)
target_link_libraries(cosim_service_fmu PUBLIC cosim_service_entries
  PRIVATE cosim_fmu_loader cosim_warnings)
add_executable(cosim_fmu fmu_main.cpp)
target_link_libraries(cosim_fmu PRIVATE cosim_service_fmu cosim_warnings)
# Runs usually use the project's FMU: build it with the service.
add_dependencies(cosim_fmu cmg_plant_fmu)
