# cosim_transport: the vendor-neutral DDS transport (include/cosim/transport/transport.hpp)
# with its Fast DDS and Cyclone DDS backends, and the in-process one (threads of one process).
# Generated IDL code stays behind this library.

add_library(cosim_transport
  src/vendor.cpp
  src/make_transport.cpp
  src/config_path.cpp
  src/wire_bounds.cpp
  src/fastdds/fastdds_participant.cpp
  src/fastdds/fastdds_qos.cpp
  src/fastdds/fastdds_transport.cpp
  src/fastdds/thread_id_cache.cpp
  src/cyclone/cyclone_domain.cpp
  src/cyclone/cyclone_participant.cpp
  src/cyclone/cyclone_qos.cpp
  src/cyclone/cyclone_transport.cpp
  src/inproc/inproc_bus.cpp
  src/inproc/inproc_delivery.cpp
  src/inproc/inproc_topic.cpp
  src/inproc/inproc_transport.cpp)
target_include_directories(cosim_transport PRIVATE src)
target_link_libraries(cosim_transport
  PUBLIC cosim_types
  PRIVATE cosim_idl_fastdds cosim_idl_cyclone cosim_warnings ${CMAKE_DL_LIBS})

# The backends' internal headers (wire conversions), for the transport's own unit tests only.
add_library(cosim_transport_internal INTERFACE)
target_include_directories(cosim_transport_internal INTERFACE src)
target_link_libraries(cosim_transport_internal INTERFACE cosim_transport cosim_idl_fastdds
                      cosim_idl_cyclone)

add_executable(cosim_pingpong tools/cosim_pingpong.cpp)
target_link_libraries(cosim_pingpong PRIVATE cosim_transport CLI11::CLI11 nlohmann_json::nlohmann_json
                      Threads::Threads cosim_warnings)

# The floor under a chain of one-way hops: a ring of processes over raw loopback UDP, no DDS.
add_executable(cosim_udp_ring tools/cosim_udp_ring.cpp)
target_link_libraries(cosim_udp_ring PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json
                      cosim_warnings)
