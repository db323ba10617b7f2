# cosim_tendon_two_phase: the pure (DDS-free) supervisor of AI Memo 617 section 6.4 and its plan
# sources: online (planner + LQR design for the exact target) and table mode (the chapter 6
# tables library, cosim_tendon_tables). SI units, time in ns.
add_library(cosim_tendon_two_phase
  two_phase_supervisor.cpp online_plan_source.cpp table_plan_source.cpp plan_message.cpp)
target_include_directories(cosim_tendon_two_phase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_tendon_two_phase PUBLIC cosim_tendon_lqr cosim_tendon_planner
                                             cosim_tendon_tables cosim_types PRIVATE cosim_warnings)
