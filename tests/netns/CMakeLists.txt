cosim_add_test(NAME netns_unit_test LABEL unit
  SOURCES link_delay_queue_test.cpp LIBS cosim_netdelay_core)
# Root and network namespaces (skipped where they cannot be made).
cosim_add_test(NAME testbed_integration_test LABEL integration TIMEOUT 300
  SOURCES testbed_test.cpp ../integration/run_helpers.cpp
  LIBS cosim_core nlohmann_json::nlohmann_json)
target_include_directories(testbed_integration_test PRIVATE ../integration)
add_dependencies(testbed_integration_test cosim_netdelay)
cosim_add_test(NAME multihost_integration_test LABEL integration TIMEOUT 600
  SOURCES multihost_test.cpp ../integration/run_helpers.cpp
  LIBS cosim_core nlohmann_json::nlohmann_json)
target_include_directories(multihost_integration_test PRIVATE ../integration)
add_dependencies(multihost_integration_test cosim_netdelay)
