# cosim_cmg_model: the pure (DDS-free) CMG plants of NASA CR-66904 (simplified eq. 23,
# nonlinear eqs. 110-112, gimbal-inertia eqs. 10-12/16-18, all with eq. 20 disturbance
# torques), their factory, the actuator limits of section IV-D, and the stepper that
# integrates a model over one held-input step.
add_library(cosim_cmg_model
  cmg_simplified_model.cpp
  cmg_nonlinear_model.cpp
  cmg_gimbal_inertia_model.cpp
  cmg_model_factory.cpp
  cmg_actuator_limits.cpp
  cmg_plant_stepper.cpp)
target_include_directories(cosim_cmg_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_cmg_model PUBLIC cosim_types cosim_cvode_integrator
                                      PRIVATE cosim_warnings)
