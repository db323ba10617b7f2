# cosim_cvode_integrator: a small RAII wrapper around SUNDIALS CVODE. No SUNDIALS type leaks into
# its header (pimpl), so users only need this target, not SUNDIALS' include paths.
add_library(cosim_cvode_integrator cvode_integrator.cpp)
target_include_directories(cosim_cvode_integrator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_cvode_integrator
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared SUNDIALS::sunnonlinsolfixedpoint_shared
          cosim_warnings)
# cosim_cvode_settings: the `cvode:` block of a CVODE plant's settings.
add_library(cosim_cvode_settings STATIC cvode_settings_from.cpp)
target_link_libraries(cosim_cvode_settings PUBLIC cosim_cvode_integrator cosim_core
  PRIVATE cosim_warnings)
