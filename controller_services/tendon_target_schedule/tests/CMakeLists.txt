cosim_add_test(NAME target_schedule_unit_test LABEL unit
  SOURCES target_schedule_test.cpp LIBS cosim_target_schedule)
