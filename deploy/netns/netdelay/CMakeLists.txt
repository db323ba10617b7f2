# cosim_netdelay: the network test bed's tools (deploy/netns/testbed): an L2 delay relay on
# AF_PACKET sockets (link latency without sch_netem) and a UDP round-trip probe.
add_library(cosim_netdelay_core link_delay_queue.cpp frame_relay.cpp udp_probe.cpp)
target_include_directories(cosim_netdelay_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_netdelay_core PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE cosim_warnings)

add_executable(cosim_netdelay netdelay_main.cpp)
target_link_libraries(cosim_netdelay PRIVATE cosim_netdelay_core cosim_core CLI11::CLI11
  cosim_warnings)
