# cosim_delay_line: header-only step-counted delay line (sensor / actuator channel delays).
add_library(cosim_delay_line INTERFACE)
target_include_directories(cosim_delay_line INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
