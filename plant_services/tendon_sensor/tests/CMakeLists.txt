cosim_add_test(NAME tendon_sensor_unit_test LABEL unit
  SOURCES backward_difference_velocity_test.cpp
  LIBS cosim_tendon_sensor_model)
