# The service (its entry, linked by its executable and by `cosim run --inproc`) and its
# executable, which also has the model-alone mode --simulate.
add_library(cosim_tendon_plant_settings STATIC tendon_settings.cpp)
target_include_directories(cosim_tendon_plant_settings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_tendon_plant_settings PUBLIC cosim_tendon_model cosim_core
  cosim_cvode_settings
  PRIVATE cosim_warnings)
add_library(cosim_service_tendon_plant STATIC tendon_plant_service.cpp)
target_link_libraries(cosim_service_tendon_plant PUBLIC cosim_service_entries
  PRIVATE cosim_tendon_plant_settings cosim_warnings)
add_executable(tendon_plant tendon_plant_main.cpp)
target_link_libraries(tendon_plant PRIVATE cosim_service_tendon_plant cosim_tendon_plant_settings
  CLI11::CLI11 cosim_warnings)
