cosim_add_test(NAME cmg_time_optimal_law_test LABEL unit
  SOURCES cmg_time_optimal_law_test.cpp double_integrator_min_time_test.cpp
  LIBS cosim_cmg_time_optimal_law cosim_cmg_model)
cosim_add_test(NAME cmg_time_optimal_reference_test LABEL reference
  SOURCES cmg_time_optimal_reference_test.cpp
  LIBS cosim_cmg_time_optimal_law cosim_cmg_model)
# The Python law (../python/cmg_time_optimal.py) bit for bit against the C++ one.
if(Python3_EXECUTABLE)
  cosim_add_test(NAME cmg_time_optimal_python_test LABEL unit
    SOURCES cmg_time_optimal_python_test.cpp LIBS cosim_cmg_time_optimal_law)
  target_compile_definitions(cmg_time_optimal_python_test PRIVATE
    COSIM_PYTHON_EXECUTABLE="${Python3_EXECUTABLE}"
    COSIM_PYTHON_LAW_DIR="${PROJECT_SOURCE_DIR}/controller_services/cmg_time_optimal/python")
endif()
