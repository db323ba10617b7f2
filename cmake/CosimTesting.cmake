# cosim_add_test(NAME name LABEL unit|reference|integration SOURCES ... LIBS ...)
# One GoogleTest executable per call, registered with CTest under the given label so each
# group can be run alone: ctest -L unit, ctest -L reference, ctest -L integration.
function(cosim_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main cosim_warnings)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  # Where tests find the binaries and the shipped scenarios ($COSIM_BIN_DIR and
  # $COSIM_SOURCE_DIR override these, e.g. to test an installed tree).
  target_compile_definitions(${T_NAME} PRIVATE
    COSIM_DEFAULT_BIN_DIR="${CMAKE_BINARY_DIR}/bin" COSIM_DEFAULT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${T_NAME}
    PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()
