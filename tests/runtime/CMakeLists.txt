cosim_add_test(NAME runtime_unit_test LABEL unit
  SOURCES duration_test.cpp scenario_test.cpp step_graph_test.cpp csv_signal_file_test.cpp
    roster_scenario_test.cpp channel_settings_test.cpp service_file_test.cpp
    python_service_spec_test.cpp record_batch_test.cpp hex_text_test.cpp
  LIBS cosim_core)
cosim_add_test(NAME scenario_input_unit_test LABEL unit
  SOURCES scenario_input_test.cpp step_graph_scale_test.cpp
  LIBS cosim_core cosim_transport_internal)
cosim_add_test(NAME orchestrator_unit_test LABEL unit
  SOURCES cmg_run_metrics_test.cpp run_metrics_test.cpp sweep_plan_test.cpp run_directory_test.cpp placement_test.cpp
    step_pacer_test.cpp service_registry_test.cpp process_launcher_test.cpp
  LIBS cosim_orchestrator)
cosim_add_test(NAME security_documents_test LABEL unit
  SOURCES security_documents_test.cpp LIBS cosim_orchestrator)
cosim_add_test(NAME tendon_run_metrics_test LABEL unit
  SOURCES tendon_run_metrics_test.cpp LIBS cosim_orchestrator cosim_tendon_lqr)
cosim_add_test(NAME run_id_unit_test LABEL unit
  SOURCES run_id_test.cpp LIBS cosim_core cosim_transport_internal)
# LivenessJudge and the /proc probe (issue 17, items 4 and 5): no DDS, forked children only.
cosim_add_test(NAME liveness_unit_test LABEL unit SOURCES liveness_test.cpp LIBS cosim_core)
