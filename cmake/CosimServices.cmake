# cosim_add_service(NAME exe SOURCES src... SERVICE_FILE NAME.service.yaml [LIBS lib...])
# A service outside the framework's own list (docs/extending.md): its executable, in
# <build>/bin, and its catalog entry, copied into <build>/services/ where every process that
# reads the catalog finds it (cosim/core/service_file.hpp).
function(cosim_add_service)
  cmake_parse_arguments(S "" "NAME;SERVICE_FILE" "SOURCES;LIBS" ${ARGN})
  add_executable(${S_NAME} ${S_SOURCES})
  target_link_libraries(${S_NAME} PRIVATE cosim_participant ${S_LIBS} cosim_warnings)
  get_filename_component(file_name ${S_SERVICE_FILE} NAME)
  configure_file(${S_SERVICE_FILE} ${CMAKE_BINARY_DIR}/services/${file_name} COPYONLY)
endfunction()
