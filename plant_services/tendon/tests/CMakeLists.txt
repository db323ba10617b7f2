# Tests of the tendon-arm models (MIT AI Memo 617): Table 2-1 reference tests, geometry / energy
# identities, domain reporting, stepper. And a benchmark executable (not a test).
cosim_add_test(NAME tendon_reference_test LABEL reference
  SOURCES tendon_reduced_table_test.cpp tendon_full_table_test.cpp
  LIBS cosim_tendon_model)
cosim_add_test(NAME tendon_model_test LABEL unit
  SOURCES tendon_geometry_test.cpp tendon_domain_test.cpp tendon_stepper_test.cpp
  LIBS cosim_tendon_model)

add_executable(tendon_step_bench tendon_step_bench.cpp)
target_link_libraries(tendon_step_bench PRIVATE cosim_tendon_model benchmark::benchmark
                                                cosim_warnings)
