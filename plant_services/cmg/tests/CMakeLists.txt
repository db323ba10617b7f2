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

# The models' own cost of a step of cmg_initial_state.yaml (plant + law, no runtime): a
# benchmark executable (not a test), read by `cosim bench` (e).
add_executable(cmg_step_bench cmg_step_bench.cpp)
target_link_libraries(cmg_step_bench PRIVATE cosim_cmg_model cosim_cmg_time_optimal_law
                                             benchmark::benchmark cosim_warnings)
