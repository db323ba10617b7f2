# cosim_cmg_time_energy_law: the pure (DDS-free) time + energy law of NASA CR-66904 section IV-E
# (the time-optimal switching curves of eqs. 38-41 with a dead zone whose width grows with the
# weighting k_bar; u3 from eq. 26) and the cost of eq. (25) over a sampled trajectory.
add_library(cosim_cmg_time_energy_law cmg_time_energy_law.cpp cmg_energy_time_cost.cpp)
target_include_directories(cosim_cmg_time_energy_law PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_cmg_time_energy_law PUBLIC cosim_types cosim_cmg_time_optimal_law
                                                PRIVATE cosim_warnings)
