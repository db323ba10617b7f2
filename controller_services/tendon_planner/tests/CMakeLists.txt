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
