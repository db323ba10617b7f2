# cosim_target_schedule: the pure (DDS-free) schedule of set-points, by step.
add_library(cosim_target_schedule target_schedule.cpp)
target_include_directories(cosim_target_schedule PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_target_schedule PUBLIC cosim_protocol cosim_tendon_lqr
  PRIVATE cosim_warnings)
