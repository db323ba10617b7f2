cosim_add_test(NAME tendon_planner_unit_test LABEL unit
  SOURCES planner_dynamics_test.cpp parabolic_line_search_test.cpp planner_gradient_test.cpp
          plan_json_test.cpp planner_gauss_newton_test.cpp
  LIBS cosim_tendon_planner)
cosim_add_test(NAME tendon_planner_reference_test LABEL reference TIMEOUT 120
  SOURCES planner_figure41_test.cpp
  LIBS cosim_tendon_planner)
cosim_add_test(NAME tendon_tables_test LABEL reference
  SOURCES trajectory_table_test.cpp
  LIBS cosim_tendon_tables)
# T_min against a direct transcription solved by Ipopt (coinor-libipopt-dev, scripts/setup.sh);
# skipped with a message when Ipopt is not installed.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
endif()
if(IPOPT_FOUND)
  cosim_add_test(NAME tendon_planner_ipopt_test LABEL reference TIMEOUT 600
    SOURCES ipopt_cross_check_test.cpp
    LIBS cosim_tendon_planner PkgConfig::IPOPT)
else()
  message(STATUS "Ipopt not found: tendon_planner_ipopt_test (T_min cross-check) not built")
endif()
cosim_add_test(NAME plan_queue_unit_test LABEL unit
  SOURCES plan_queue_test.cpp LIBS cosim_tendon_planner cosim_protocol)
