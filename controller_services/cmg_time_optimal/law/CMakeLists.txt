# cosim_cmg_time_optimal_law: the pure (DDS-free) suboptimal time-optimal feedback law of
# NASA CR-66904, eqs. (26), (27), (38)-(41), and the double-integrator minimum times it is
# compared against (Table II, section IV-C).
add_library(cosim_cmg_time_optimal_law cmg_time_optimal_law.cpp double_integrator_min_time.cpp)
target_include_directories(cosim_cmg_time_optimal_law PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_cmg_time_optimal_law PUBLIC cosim_types PRIVATE cosim_warnings)
