cosim_add_test(NAME tendon_lqr_unit_test LABEL unit
  SOURCES care_solver_test.cpp tendon_setpoint_test.cpp tendon_steady_state_test.cpp
          tendon_linearization_test.cpp tendon_lqr_feedback_test.cpp gain_table_test.cpp
          delay_margin_test.cpp
  LIBS cosim_tendon_lqr)
cosim_add_test(NAME tendon_lqr_reference_test LABEL reference
  SOURCES tendon_lqr_reference_test.cpp
  LIBS cosim_tendon_lqr)
