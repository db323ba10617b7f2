cosim_add_test(NAME cmg_polar_law_test LABEL unit
  SOURCES cmg_polar_state_test.cpp polar_feedback_table_test.cpp
  LIBS cosim_cmg_polar_law cosim_cmg_model)
cosim_add_test(NAME cmg_polar_reference_test LABEL reference
  SOURCES cmg_polar_reference_test.cpp
  LIBS cosim_cmg_polar_law cosim_cmg_model)
