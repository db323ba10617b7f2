# The `cosim` Python module (pybind11 over cosim_participant), built into <build>/python where
# `cosim run` points PYTHONPATH for `service: python` participants (docs/python.md).
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "cosim Python module: not built (needs python3-dev and pybind11-dev)")
  return()
endif()
pybind11_add_module(cosim_python MODULE NO_EXTRAS
  cosim_module.cpp python_values.cpp python_participant.cpp python_callback.cpp)
set_target_properties(cosim_python PROPERTIES OUTPUT_NAME cosim
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python CXX_VISIBILITY_PRESET hidden)
target_link_libraries(cosim_python PRIVATE cosim_participant cosim_warnings)

# The module's value classes and the Python CMG law, in Python (no run).
add_test(NAME cosim_python_module_test
  COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/tests -v)
set_tests_properties(cosim_python_module_test PROPERTIES LABELS unit
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
