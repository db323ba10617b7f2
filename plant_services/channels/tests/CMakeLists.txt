cosim_add_test(NAME delay_line_test LABEL unit
  SOURCES delay_line_test.cpp
  LIBS cosim_delay_line)
