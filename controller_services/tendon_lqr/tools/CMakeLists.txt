# tendon_design: off-line design command for the tendon-arm regulator. One function per
# subcommand, each in its own file (gains, plan, table).
add_executable(tendon_design tendon_design_main.cpp gains_command.cpp margin_command.cpp plan_command.cpp
                             table_command.cpp)
target_link_libraries(tendon_design PRIVATE cosim_tendon_lqr cosim_tendon_planner cosim_tendon_tables CLI11::CLI11
                                    nlohmann_json::nlohmann_json cosim_warnings)
