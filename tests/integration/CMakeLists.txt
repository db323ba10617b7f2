cosim_add_test(NAME cosim_run_integration_test LABEL integration TIMEOUT 600
  SOURCES cosim_run_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
cosim_add_test(NAME tendon_run_integration_test LABEL integration TIMEOUT 300
  SOURCES tendon_run_test.cpp run_helpers.cpp
  LIBS cosim_core cosim_tendon_model nlohmann_json::nlohmann_json)
target_include_directories(tendon_run_integration_test PRIVATE
  ${PROJECT_SOURCE_DIR}/plant_services/tendon/tests)
cosim_add_test(NAME cmg_report_reference_test LABEL reference TIMEOUT 600
  SOURCES cmg_report_test.cpp run_helpers.cpp
  LIBS cosim_core cosim_cmg_outer_gimbal_law nlohmann_json::nlohmann_json)

# A process outside any run's roster that writes on a run's topic (used by swap_failover_test).
add_executable(cosim_stray_writer stray_writer_main.cpp)
target_link_libraries(cosim_stray_writer PRIVATE cosim_core cosim_transport CLI11::CLI11
  cosim_warnings)
cosim_add_test(NAME swap_failover_integration_test LABEL integration TIMEOUT 900
  SOURCES swap_failover_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
add_dependencies(swap_failover_integration_test cosim_stray_writer)
# Issue 14: DDS-Security (cosim pki init, secured runs, strangers refused).
cosim_add_test(NAME security_integration_test LABEL integration TIMEOUT 900
  SOURCES security_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
add_dependencies(security_integration_test cosim_stray_writer)
cosim_add_test(NAME tendon_move_integration_test LABEL integration TIMEOUT 600
  SOURCES tendon_move_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
cosim_add_test(NAME channel_delay_integration_test LABEL integration TIMEOUT 900
  SOURCES channel_delay_test.cpp run_helpers.cpp
  LIBS cosim_core cosim_tendon_lqr nlohmann_json::nlohmann_json)
cosim_add_test(NAME channel_jitter_integration_test LABEL integration TIMEOUT 900
  SOURCES channel_jitter_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
cosim_add_test(NAME sweep_integration_test LABEL integration TIMEOUT 900
  SOURCES sweep_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
# Run ids, a second orchestrator, shared run directories, a full disk (issue 17, defects 1-3).
cosim_add_test(NAME run_isolation_integration_test LABEL integration TIMEOUT 600
  SOURCES run_isolation_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
# Truthful fault detection (issue 17, items 4, 5, 8): frozen participants on both vendors, a
# short STOP/CONT, a stopped orchestrator, a second process under a name in use.
cosim_add_test(NAME fault_detection_integration_test LABEL integration TIMEOUT 600
  SOURCES fault_detection_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
# The lookahead window (issue 12): the same bytes for every window, vendor and scenario shape.
cosim_add_test(NAME lookahead_window_integration_test LABEL integration TIMEOUT 600
  SOURCES lookahead_window_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
# cosim plot and cosim replay (issue 16): PNGs of real runs, replays against a recording.
cosim_add_test(NAME replay_plot_integration_test LABEL integration TIMEOUT 600
  SOURCES replay_plot_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
# cosim kill (issue 16, operator safety): signals exactly one run's participant.
cosim_add_test(NAME kill_command_integration_test LABEL integration TIMEOUT 300
  SOURCES kill_command_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
# The README's Python snippets, run as printed (issue 16).
cosim_add_test(NAME readme_python_integration_test LABEL integration TIMEOUT 300
  SOURCES readme_python_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
# `cosim run --inproc` against the same runs over Cyclone (issue 12).
cosim_add_test(NAME inproc_run_integration_test LABEL integration TIMEOUT 900
  SOURCES inproc_run_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
# Issue 18: the tendon planner and regulator as separate processes (event ports).
cosim_add_test(NAME tendon_planner_integration_test LABEL integration TIMEOUT 900
  SOURCES tendon_planner_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
# Issue 15: `cosim inspect` and `cosim echo` on a live run (read-only, over DDS).
cosim_add_test(NAME inspect_echo_integration_test LABEL integration TIMEOUT 600
  SOURCES inspect_echo_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
# Issue 15: the SDK's worked example (controller_services/cmg_pd), a service of its own folder.
cosim_add_test(NAME sdk_example_integration_test LABEL integration TIMEOUT 600
  SOURCES sdk_example_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
# Issue 15: python participants (the `cosim` module) as controller, swapped in and failed over to.
if(TARGET cosim_python)
  cosim_add_test(NAME python_participant_integration_test LABEL integration TIMEOUT 900
    SOURCES python_participant_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
  add_dependencies(python_participant_integration_test cosim_python)
endif()
# Issue 15: FMI 2.0 co-simulation FMUs as participants (the CMG plant FMU against cmg_plant).
cosim_add_test(NAME fmu_plant_integration_test LABEL integration TIMEOUT 900
  SOURCES fmu_plant_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
add_dependencies(fmu_plant_integration_test cmg_plant_fmu)
