# Transport tests: wire conversions (unit), both vendors in one process (integration), and the
# two-process ping-pong tool (integration).
cosim_add_test(NAME transport_wire_test LABEL unit
  SOURCES wire_conversion_test.cpp
  LIBS cosim_transport_internal)

cosim_add_test(NAME transport_interop_test LABEL integration
  SOURCES interop_test.cpp
  LIBS cosim_transport)

cosim_add_test(NAME transport_pingpong_test LABEL integration
  SOURCES pingpong_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(transport_pingpong_test cosim_pingpong cosim_udp_ring)

cosim_add_test(NAME transport_inproc_test LABEL unit
  SOURCES inproc_transport_test.cpp
  LIBS cosim_transport Threads::Threads)

cosim_add_test(NAME transport_inproc_delivery_test LABEL unit
  SOURCES inproc_delivery_test.cpp
  LIBS cosim_transport_internal Threads::Threads)

cosim_add_test(NAME transport_thread_id_cache_test LABEL unit
  SOURCES thread_id_cache_test.cpp
  LIBS cosim_transport_internal Threads::Threads)
