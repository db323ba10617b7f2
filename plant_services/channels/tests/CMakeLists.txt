cosim_add_test(NAME delay_line_test LABEL unit
  SOURCES delay_line_test.cpp
  LIBS cosim_delay_line)
cosim_add_test(NAME measurement_noise_test LABEL unit
  SOURCES measurement_noise_test.cpp
  LIBS cosim_delay_line)
