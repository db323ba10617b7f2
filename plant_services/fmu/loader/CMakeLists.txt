# cosim_fmu_loader: FMI 2.0 co-simulation FMUs without DDS (unzip with libzip, modelDescription
# with tinyxml2, dlopen). Linked by the fmu service and by cosim_core (whose check_settings reads
# an FMU's modelDescription so that `cosim validate` refuses a bad one).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET GLOBAL libzip)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET GLOBAL tinyxml2)
add_library(cosim_fmu_loader fmu_archive.cpp model_description.cpp fmu_instance.cpp)
target_include_directories(cosim_fmu_loader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_fmu_loader PRIVATE PkgConfig::LIBZIP PkgConfig::TINYXML2 ${CMAKE_DL_LIBS}
  cosim_warnings)
