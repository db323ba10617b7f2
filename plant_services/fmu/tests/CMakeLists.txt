# The FMU loader on the project's own FMU (build/fmu/cmg_plant.fmu) and on broken ones.
cosim_add_test(NAME fmu_loader_test LABEL unit
  SOURCES fmu_loader_test.cpp
  LIBS cosim_fmu_loader cosim_cmg_model)
add_dependencies(fmu_loader_test cmg_plant_fmu)
cosim_add_test(NAME fmu_settings_test LABEL unit
  SOURCES fmu_settings_test.cpp
  LIBS cosim_core)
add_dependencies(fmu_settings_test cmg_plant_fmu)
