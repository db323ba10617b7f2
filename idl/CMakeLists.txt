# The single source of every wire type. Both vendors' code is generated here at build time:
#   cosim_idl_fastdds  (C++, fastddsgen)  -> <build>/idl/gen/fastdds  (#include "fastdds/cmg.h")
#   cosim_idl_cyclone  (C, idlc)          -> <build>/idl/gen/cyclone  (#include "cyclone/cmg.h")
# Only the transport backends link these; everything else sees the plain types.
include(${PROJECT_SOURCE_DIR}/cmake/CosimIdl.cmake)

set(COSIM_IDLS
    ${CMAKE_CURRENT_SOURCE_DIR}/sample_header.idl
    ${CMAKE_CURRENT_SOURCE_DIR}/cosim_protocol.idl
    ${CMAKE_CURRENT_SOURCE_DIR}/ping.idl
    ${CMAKE_CURRENT_SOURCE_DIR}/cmg.idl
    ${CMAKE_CURRENT_SOURCE_DIR}/tendon.idl
    ${CMAKE_CURRENT_SOURCE_DIR}/channel.idl)

cosim_idl_fastdds(TARGET cosim_idl_fastdds OUTDIR ${CMAKE_CURRENT_BINARY_DIR}/gen/fastdds
                  IDLS ${COSIM_IDLS})
cosim_idl_cyclone(TARGET cosim_idl_cyclone OUTDIR ${CMAKE_CURRENT_BINARY_DIR}/gen/cyclone
                  IDLS ${COSIM_IDLS})
