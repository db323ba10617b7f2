# cosim_channel_model: the impairments of a channel, no DDS: delay line, jitter distributions,
# loss processes, the delivery schedule (fates of samples), the receiving end (newest wins) and
# value shaping (bias, noise, quantization, saturation).
add_library(cosim_channel_model STATIC jitter_sampler.cpp loss_process.cpp delivery_schedule.cpp)
target_include_directories(cosim_channel_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_channel_model PUBLIC cosim_core PRIVATE cosim_warnings)
