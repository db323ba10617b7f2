# The SDK's worked example (docs/extending.md): a service in one folder. The law is a header, the
# service and its main one file, the catalog entry cmg_pd.service.yaml (copied into
# <build>/services/), and the law's test.
cosim_add_service(NAME cmg_pd SOURCES cmg_pd_service.cpp SERVICE_FILE cmg_pd.service.yaml
  LIBS cosim_cmg_time_optimal_law)
cosim_add_test(NAME cmg_pd_law_test LABEL reference SOURCES cmg_pd_law_test.cpp
  LIBS cosim_cmg_time_optimal_law cosim_cmg_model)
