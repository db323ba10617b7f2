add_library(cosim_types INTERFACE)
target_include_directories(cosim_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
cosim_add_subdirs(transport core protocol python)
