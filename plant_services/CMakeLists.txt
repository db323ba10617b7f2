cosim_add_subdirs(integrator cmg/model channels/model cmg/tests channels/tests cmg/service
  channels/service cmg_disturbance recorder tendon/model tendon/tests tendon/service)
cosim_add_subdirs(tendon_sensor replay_source fmu/loader fmu/service fmu/tests cmg/fmu)
cosim_add_subdirs(cmg_linear)
