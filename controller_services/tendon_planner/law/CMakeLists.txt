# cosim_tendon_planner: the pure (DDS-free) time-optimal planner of AI Memo 617 chapters 3-4 on
# the reduced model (eqs. 2.49-2.62): costate integration, bounded conjugate gradient (eqs.
# 4.1-4.10), parabolic line search and free final time (section 4.3), JSON result. SI units.
add_library(cosim_tendon_planner
  planner_dynamics.cpp planner_trajectory.cpp parabolic_line_search.cpp
  bounded_conjugate_gradient.cpp bounded_gauss_newton.cpp axis_bang_bang.cpp solution_analysis.cpp
  time_optimal_planner.cpp plan_json.cpp)
target_include_directories(cosim_tendon_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_tendon_planner PUBLIC cosim_tendon_model nlohmann_json::nlohmann_json
                                           PRIVATE cosim_warnings Eigen3::Eigen)

# cosim_tendon_tables: chapter 6 of AI Memo 617: the straight-line approximation of the
# open-loop controls (figure 6-3) and the trajectory table with the section 6.2 symmetries over
# the workspace partition of cosim_tendon_lqr (which also holds the gain table of section 6.3).
add_library(cosim_tendon_tables straight_line_profile.cpp trajectory_table.cpp)
target_include_directories(cosim_tendon_tables PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_tendon_tables PUBLIC cosim_tendon_planner cosim_tendon_lqr
                                          nlohmann_json::nlohmann_json
                                          PRIVATE cosim_warnings Eigen3::Eigen)
