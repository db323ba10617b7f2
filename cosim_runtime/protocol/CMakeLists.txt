# The protocol core: lock-step rules as pure state machines (no DDS, no threads, no clock).
add_library(cosim_protocol step_coordinator.cpp participant_stepper.cpp event_timeline.cpp)
target_link_libraries(cosim_protocol PUBLIC cosim_core nlohmann_json::nlohmann_json
  PRIVATE cosim_warnings)
