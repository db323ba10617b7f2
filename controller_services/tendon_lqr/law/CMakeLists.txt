# cosim_tendon_lqr: the pure (DDS-free) regulator of AI Memo 617 chapter 5: set-points in
# (theta, phi, psi) or (alpha, beta, psi) (eq. 2.1, figure 2-4), the steady-state control of
# eqs. (5.1), (5.14), the linearization (5.5), a continuous algebraic Riccati solver
# (5.11)-(5.12), the LQR design and the clamped feedback law (6.3), (5.13); the workspace
# partition (eq. 6.1) and the gain table of section 6.3. SI units.
add_library(cosim_tendon_lqr
  tendon_setpoint.cpp tendon_steady_state.cpp tendon_linearization.cpp continuous_lyapunov.cpp
  care_solver.cpp tendon_lqr_design.cpp tendon_lqr_feedback.cpp workspace_partition.cpp
  gain_table.cpp delay_margin.cpp)
target_include_directories(cosim_tendon_lqr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_tendon_lqr PUBLIC cosim_tendon_model Eigen3::Eigen nlohmann_json::nlohmann_json
                                       PRIVATE cosim_warnings)
