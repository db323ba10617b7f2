cmake_minimum_required(VERSION 3.25)
project(cosim_dds VERSION 0.1.0 LANGUAGES C CXX)

# A distributed co-simulation framework over DDS (Fast DDS and Cyclone DDS) for control
# experiments. See README.md for the commands; ../shared/design for the design sketch.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

# Every executable lands in <build>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(SUNDIALS REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

# Warnings are errors for the project's own code (generated IDL code gets its own flags).
add_library(cosim_warnings INTERFACE)
target_compile_options(cosim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Werror)
# g++ 12 at -O3 (Release) reports -Wrestrict inside libstdc++ for `"literal" + std::string&&`
# (GCC bug 105329, fixed in 13): a false positive in the library's code, not ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(cosim_warnings INTERFACE -Wno-restrict)
endif()

enable_testing()
include(GoogleTest)
include(cmake/CosimTesting.cmake)
include(cmake/AddSubdirs.cmake)
include(cmake/CosimServices.cmake)

# Deploy files (DDS configs, scenarios) are copied next to the binaries: <build>/deploy.
file(COPY deploy DESTINATION ${CMAKE_BINARY_DIR})

add_subdirectory(idl)
add_subdirectory(cosim_runtime)
add_subdirectory(plant_services)
add_subdirectory(controller_services)
add_subdirectory(service_registry)
add_subdirectory(orchestrator)
add_subdirectory(deploy/netns/netdelay)
add_subdirectory(tests)
