cosim_add_test(NAME cosim_run_integration_test LABEL integration TIMEOUT 600
  SOURCES cosim_run_test.cpp run_helpers.cpp LIBS cosim_core nlohmann_json::nlohmann_json)
