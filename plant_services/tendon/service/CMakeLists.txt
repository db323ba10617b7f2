add_executable(tendon_plant tendon_plant_main.cpp tendon_settings.cpp)
target_link_libraries(tendon_plant PRIVATE cosim_tendon_model cosim_participant CLI11::CLI11
  cosim_warnings)
