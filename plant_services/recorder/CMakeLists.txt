# The IDL text of the data types, for the MCAP schemas (embed_idl.cmake).
set(COSIM_RECORDER_IDLS cmg.idl tendon.idl channel.idl)
set(COSIM_RECORDER_IDL_DEPS)
list(JOIN COSIM_RECORDER_IDLS "," COSIM_RECORDER_IDL_ARG)
foreach(idl IN LISTS COSIM_RECORDER_IDLS ITEMS sample_header.idl)
  list(APPEND COSIM_RECORDER_IDL_DEPS ${PROJECT_SOURCE_DIR}/idl/${idl})
endforeach()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/idl_texts.inc
  COMMAND ${CMAKE_COMMAND} -D CC=${CMAKE_C_COMPILER} -D IDL_DIR=${PROJECT_SOURCE_DIR}/idl
          -D OUT=${CMAKE_CURRENT_BINARY_DIR}/idl_texts.inc -D IDLS=${COSIM_RECORDER_IDL_ARG}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_idl.cmake
  DEPENDS ${COSIM_RECORDER_IDL_DEPS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_idl.cmake
  COMMENT "Embedding the IDL schemas for recording.mcap"
  VERBATIM)

find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

# The MCAP writer alone (no DDS, no runtime): mcap_writer_unit_test takes its files apart.
add_library(cosim_mcap_writer STATIC mcap_writer.cpp)
target_include_directories(cosim_mcap_writer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_mcap_writer PUBLIC ZLIB::ZLIB PkgConfig::ZSTD PRIVATE cosim_warnings)

# recording.mcap: schemas, channels and CDR samples of the recorded signals.
add_library(cosim_mcap_recording STATIC mcap_recording.cpp idl_schemas.cpp
                                        ${CMAKE_CURRENT_BINARY_DIR}/idl_texts.inc)
target_include_directories(cosim_mcap_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cosim_mcap_recording PUBLIC cosim_mcap_writer cosim_core
                      PRIVATE nlohmann_json::nlohmann_json cosim_warnings)

# The service (its entry, linked by its executable and by `cosim run --inproc`) and its executable.
add_library(cosim_service_recorder STATIC recorder_service.cpp)
target_link_libraries(cosim_service_recorder PUBLIC cosim_service_entries
  PRIVATE cosim_mcap_recording cosim_warnings)
add_executable(cosim_recorder recorder_main.cpp)
target_link_libraries(cosim_recorder PRIVATE cosim_service_recorder cosim_warnings)

add_subdirectory(tests)
