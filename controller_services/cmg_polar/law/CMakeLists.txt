# cosim_cmg_polar_law: the pure (DDS-free) polar-coordinate feedback law of NASA CR-66904
# section IV-G and the appendix (states p, r, psi, s, eta of eqs. 45-95; Tables A-1, A-2; the
# psi = +-pi/6 switching of Figure A-1) and the reduced system of eqs. (105)-(107) for tests.
add_library(cosim_cmg_polar_law cmg_polar_state.cpp polar_feedback_table.cpp cmg_polar_law.cpp
                                polar_reduced_model.cpp)
target_include_directories(cosim_cmg_polar_law PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_cmg_polar_law PUBLIC cosim_types PRIVATE cosim_warnings)
