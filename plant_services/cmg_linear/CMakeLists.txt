# The SDK's worked example of a plant (docs/extending.md): a service in one folder, like
# controller_services/cmg_pd. The model is a header, the service and its main one file, the
# catalog entry cmg_linear_plant.service.yaml, and the model's test.
cosim_add_service(NAME cmg_linear_plant SOURCES cmg_linear_plant_service.cpp
  SERVICE_FILE cmg_linear_plant.service.yaml)
cosim_add_test(NAME cmg_linear_model_test LABEL reference SOURCES cmg_linear_model_test.cpp
  LIBS cosim_cmg_model)
