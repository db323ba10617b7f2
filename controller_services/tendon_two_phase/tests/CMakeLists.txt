cosim_add_test(NAME tendon_two_phase_unit_test LABEL unit
  SOURCES two_phase_supervisor_test.cpp
  LIBS cosim_tendon_two_phase)
# Issue 18: the plan as a wire value, and planning from where the arm is.
cosim_add_test(NAME tendon_plan_message_test LABEL reference TIMEOUT 120
  SOURCES plan_message_test.cpp
  LIBS cosim_tendon_two_phase)
# Issue 18: the memo's tables asked from where the arm is (upright rest only).
cosim_add_test(NAME tendon_table_plan_from_test LABEL unit TIMEOUT 120
  SOURCES table_plan_source_test.cpp
  LIBS cosim_tendon_two_phase)
