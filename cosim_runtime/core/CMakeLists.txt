add_library(cosim_core
  duration.cpp
  settings.cpp
  scenario.cpp
  service_catalog.cpp
  python_service_spec.cpp
  step_graph.cpp
  sample_lags.cpp
  channel_settings.cpp
  csv_signal_file.cpp
  run_id.cpp
  signal_flag.cpp
  state_blob.cpp
  hex_text.cpp
  record_batch.cpp
  liveness.cpp
  security_dir.cpp
  fmu_settings.cpp
  run_config_scenario.cpp
  service_file.cpp
  settings_keys.cpp
)
target_include_directories(cosim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(cosim_core PUBLIC cosim_types yaml-cpp PRIVATE cosim_fmu_loader cosim_warnings)

# The participant side of the protocol (needs a DDS transport).
add_library(cosim_participant participant_runtime.cpp run_service.cpp service_main.cpp)
target_link_libraries(cosim_participant PUBLIC cosim_core cosim_protocol cosim_transport CLI11::CLI11 Threads::Threads
  PRIVATE cosim_warnings)
