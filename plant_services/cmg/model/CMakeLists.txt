# cosim_cmg_model: the pure (DDS-free) simplified CMG plant of NASA CR-66904 (eq. 23 + eq. 20
# disturbance torques) and the stepper that integrates it over one held-input step.
add_library(cosim_cmg_model cmg_simplified_model.cpp cmg_plant_stepper.cpp)
target_include_directories(cosim_cmg_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_cmg_model PUBLIC cosim_types cosim_cvode_integrator
                                      PRIVATE cosim_warnings)
