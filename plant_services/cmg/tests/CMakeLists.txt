cosim_add_test(NAME cvode_integrator_test LABEL unit
  SOURCES cvode_integrator_test.cpp
  LIBS cosim_cvode_integrator)
cosim_add_test(NAME cmg_model_test LABEL unit
  SOURCES cmg_simplified_model_test.cpp cmg_plant_stepper_test.cpp
  LIBS cosim_cmg_model)
cosim_add_test(NAME cmg_plant_models_test LABEL unit
  SOURCES cmg_nonlinear_model_test.cpp cmg_gimbal_inertia_model_test.cpp
          cmg_model_factory_test.cpp cmg_actuator_limits_test.cpp
  LIBS cosim_cmg_model)
cosim_add_test(NAME cmg_model_fidelity_reference_test LABEL reference
  SOURCES cmg_model_fidelity_reference_test.cpp
  LIBS cosim_cmg_model cosim_cmg_time_optimal_law)
cosim_add_test(NAME step_segments_test LABEL unit
  SOURCES step_segments_test.cpp
  LIBS cosim_cmg_model)
