# The CMG plant as an FMI 2.0 co-simulation FMU, built from the project's own model code:
# build/fmu/cmg_plant.fmu = modelDescription.xml (written by cmg_plant_fmu_description from the
# FMU's variable table) + binaries/linux64/cmg_plant.so, zipped.
find_program(COSIM_ZIP zip REQUIRED)
# The model code goes into a shared library: position-independent (no effect on the arithmetic,
# so cmg_plant and the FMU still compute the same bits).
set_property(TARGET cosim_cmg_model cosim_cvode_integrator PROPERTY POSITION_INDEPENDENT_CODE ON)

set(COSIM_CMG_FMU_STAGE ${CMAKE_BINARY_DIR}/fmu/cmg_plant)
add_library(cmg_plant_fmu_binary SHARED cmg_plant_fmu.cpp)
set_target_properties(cmg_plant_fmu_binary PROPERTIES PREFIX "" OUTPUT_NAME cmg_plant
  LIBRARY_OUTPUT_DIRECTORY ${COSIM_CMG_FMU_STAGE}/binaries/linux64
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(cmg_plant_fmu_binary PRIVATE ${PROJECT_SOURCE_DIR}/plant_services/fmu/loader)
# Only the fmi2 functions are exported; the statically linked model code stays private.
target_link_options(cmg_plant_fmu_binary PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
target_link_libraries(cmg_plant_fmu_binary PRIVATE cosim_cmg_model cosim_warnings)

add_executable(cmg_plant_fmu_description cmg_plant_fmu_description_main.cpp)
set_target_properties(cmg_plant_fmu_description PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fmu)
target_link_libraries(cmg_plant_fmu_description PRIVATE cosim_cmg_model cosim_warnings)

add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/fmu/cmg_plant.fmu
  COMMAND cmg_plant_fmu_description ${COSIM_CMG_FMU_STAGE}/modelDescription.xml
  COMMAND ${CMAKE_COMMAND} -E rm -f ${CMAKE_BINARY_DIR}/fmu/cmg_plant.fmu
  COMMAND ${COSIM_ZIP} -q -X -r ${CMAKE_BINARY_DIR}/fmu/cmg_plant.fmu modelDescription.xml
          binaries
  WORKING_DIRECTORY ${COSIM_CMG_FMU_STAGE}
  DEPENDS cmg_plant_fmu_binary cmg_plant_fmu_description
  COMMENT "Zipping build/fmu/cmg_plant.fmu"
  VERBATIM)
add_custom_target(cmg_plant_fmu ALL DEPENDS ${CMAKE_BINARY_DIR}/fmu/cmg_plant.fmu)
