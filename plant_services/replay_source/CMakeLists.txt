# The service (its entry, linked by its executable and by `cosim run --inproc`) and its executable.
add_library(cosim_service_replay_source STATIC service/replay_source_service.cpp)
target_link_libraries(cosim_service_replay_source PUBLIC cosim_service_entries
  PRIVATE cosim_warnings)
add_executable(cosim_replay_source service/replay_source_main.cpp)
target_link_libraries(cosim_replay_source PRIVATE cosim_service_replay_source cosim_warnings)
