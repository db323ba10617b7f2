cosim_add_test(NAME tendon_two_phase_unit_test LABEL unit
  SOURCES two_phase_supervisor_test.cpp
  LIBS cosim_tendon_two_phase)
