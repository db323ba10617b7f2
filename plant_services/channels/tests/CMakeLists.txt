cosim_add_test(NAME delay_line_test LABEL unit
  SOURCES delay_line_test.cpp
  LIBS cosim_channel_model)
cosim_add_test(NAME measurement_noise_test LABEL unit
  SOURCES measurement_noise_test.cpp
  LIBS cosim_channel_model)
cosim_add_test(NAME channel_impairment_test LABEL unit
  SOURCES jitter_sampler_test.cpp loss_process_test.cpp delivery_schedule_test.cpp
  LIBS cosim_channel_model)
