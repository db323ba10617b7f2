# Each service (its entry, linked by its executable and by `cosim run --inproc`) and its
# executable.
foreach(exe cmg_sensor cmg_actuator tendon_actuator)
  add_library(cosim_service_${exe} STATIC ${exe}_service.cpp)
  target_include_directories(cosim_service_${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(cosim_service_${exe} PUBLIC cosim_service_entries
    PRIVATE cosim_channel_model cosim_warnings)
  add_executable(${exe} ${exe}_main.cpp)
  target_link_libraries(${exe} PRIVATE cosim_service_${exe} cosim_warnings)
endforeach()
