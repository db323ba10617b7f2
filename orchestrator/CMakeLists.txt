add_library(cosim_orchestrator
  src/process_launcher.cpp
  src/participant_command.cpp
  src/inproc_launcher.cpp
  src/coordinator.cpp
  src/cmg_run_metrics.cpp
  src/tendon_run_metrics.cpp
  src/run_directory.cpp
  src/run_metrics.cpp
  src/run_session.cpp
  src/bench.cpp
  src/sweep_bench.cpp
  src/event_port_bench.cpp
  src/dds_host_config.cpp
  src/run_placement.cpp
  src/latency_command.cpp
  src/step_pacer.cpp
  src/study_runner.cpp
  src/shell_command.cpp
  src/gnuplot.cpp
  src/plot_command.cpp
  src/replay_command.cpp
  src/kill_command.cpp
  src/swap_command.cpp
  src/pki_command.cpp
  src/security_bench.cpp
  src/security_documents.cpp
  src/sweep_plan.cpp
  src/sweep_command.cpp
  src/set_up_check.cpp
  src/live_run.cpp
  src/inspect_command.cpp
  src/echo_command.cpp
  studies/cmg_table1_study.cpp
  studies/cmg_table2_study.cpp
  studies/cmg_delay_study.cpp
  studies/cmg_energy_study.cpp
  studies/cmg_polar_study.cpp
  studies/tendon_move_study.cpp
  studies/channel_study.cpp
  studies/cmg_limit_cycle_study.cpp
  studies/tendon_delay_margin_study.cpp
)
target_include_directories(cosim_orchestrator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Python participants run with the interpreter the `cosim` module was built for.
if(Python3_EXECUTABLE)
  set(cosim_python_executable ${Python3_EXECUTABLE})
else()
  set(cosim_python_executable /usr/bin/python3)
endif()
set_source_files_properties(src/participant_command.cpp PROPERTIES
  COMPILE_DEFINITIONS COSIM_PYTHON_EXECUTABLE="${cosim_python_executable}")
target_link_libraries(cosim_orchestrator PUBLIC cosim_core cosim_protocol cosim_transport nlohmann_json::nlohmann_json
  Threads::Threads cosim_service_registry PRIVATE cosim_cmg_time_optimal_law cosim_cmg_polar_law cosim_tendon_target_settings
  cosim_tendon_lqr
  cosim_warnings)

add_executable(cosim src/cosim_main.cpp)
target_link_libraries(cosim PRIVATE cosim_orchestrator CLI11::CLI11 cosim_warnings)

cosim_add_subdirs(tests)
