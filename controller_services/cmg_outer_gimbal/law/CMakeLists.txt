# cosim_cmg_outer_gimbal_law: the pure (DDS-free) outer-gimbal z-axis bang-bang law of
# NASA CR-66904 section IV-C (u1 = u2 = 0, u3 = -beta sgn[...]) and its closed-form minimum time.
add_library(cosim_cmg_outer_gimbal_law cmg_outer_gimbal_law.cpp outer_gimbal_min_time.cpp)
target_include_directories(cosim_cmg_outer_gimbal_law PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_cmg_outer_gimbal_law PUBLIC cosim_types PRIVATE cosim_warnings)
