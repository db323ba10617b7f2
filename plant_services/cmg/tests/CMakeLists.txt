cosim_add_test(NAME cvode_integrator_test LABEL unit
  SOURCES cvode_integrator_test.cpp
  LIBS cosim_cvode_integrator)
cosim_add_test(NAME cmg_model_test LABEL unit
  SOURCES cmg_simplified_model_test.cpp cmg_plant_stepper_test.cpp
  LIBS cosim_cmg_model)
