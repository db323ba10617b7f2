# The MCAP writer alone (unit), the sample bytes against both vendors' serializers (unit), and
# recordings of real runs read by the reference TypeScript reader (integration).
cosim_add_test(NAME mcap_writer_unit_test LABEL unit
  SOURCES mcap_writer_test.cpp
  LIBS cosim_mcap_writer)

cosim_add_test(NAME cdr_encoding_unit_test LABEL unit
  SOURCES cdr_encoding_test.cpp cyclone_loop.cpp
  LIBS cosim_mcap_recording cosim_transport_internal)
target_include_directories(cdr_encoding_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/transport)

cosim_add_test(NAME mcap_recording_integration_test LABEL integration TIMEOUT 600
  SOURCES mcap_recording_test.cpp ${PROJECT_SOURCE_DIR}/tests/integration/run_helpers.cpp
  LIBS cosim_core nlohmann_json::nlohmann_json)
target_include_directories(mcap_recording_integration_test PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/integration)
