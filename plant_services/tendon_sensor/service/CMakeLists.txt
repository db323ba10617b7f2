# The service (its entry, linked by its executable and by `cosim run --inproc`) and its executable.
add_library(cosim_service_tendon_sensor STATIC tendon_sensor_service.cpp)
target_include_directories(cosim_service_tendon_sensor PRIVATE
  ${PROJECT_SOURCE_DIR}/plant_services/channels/service)
target_link_libraries(cosim_service_tendon_sensor PUBLIC cosim_service_entries
  PRIVATE cosim_tendon_sensor_model cosim_channel_model cosim_warnings)
add_executable(tendon_sensor tendon_sensor_main.cpp)
target_link_libraries(tendon_sensor PRIVATE cosim_service_tendon_sensor cosim_warnings)
