add_library(cosim_cmg_disturbance model/disturbance_schedule.cpp)
target_include_directories(cosim_cmg_disturbance PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/model)
target_link_libraries(cosim_cmg_disturbance PUBLIC cosim_types PRIVATE cosim_warnings)

# The service (its entry, linked by its executable and by `cosim run --inproc`) and its executable.
add_library(cosim_service_cmg_disturbance STATIC service/cmg_disturbance_service.cpp)
target_link_libraries(cosim_service_cmg_disturbance PUBLIC cosim_service_entries
  PRIVATE cosim_cmg_disturbance cosim_warnings)
add_executable(cmg_disturbance service/cmg_disturbance_main.cpp)
target_link_libraries(cmg_disturbance PRIVATE cosim_service_cmg_disturbance cosim_warnings)

cosim_add_test(NAME disturbance_schedule_test LABEL reference
  SOURCES tests/disturbance_schedule_test.cpp LIBS cosim_cmg_disturbance)
