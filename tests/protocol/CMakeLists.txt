# The protocol core (issue 12): every rule of the orchestrator's lock step, roster, swaps,
# fault policies, deadline and admission, with no DDS, no threads and no clock.
cosim_add_test(NAME protocol_unit_test LABEL unit
  SOURCES step_coordinator_test.cpp participant_stepper_test.cpp event_timeline_test.cpp
  LIBS cosim_protocol)
