# The SDK's worked example (docs/extending.md): the CMG initial-state case of NASA CR-66904
# section IV-D with the PD law of controller_services/cmg_pd/ instead of the time-optimal one.
# A service brought in from its own folder: its catalog entry is cmg_pd.service.yaml.
name: cmg_pd
description: initial platform error driven to zero by the SDK example's PD law
step: 5ms
duration: 30s
seed: 1
participants:
  plant:
    service: cmg_plant
    model: simplified
    initial_state: {theta_x: 7.5e-4, theta_x_dot: 0.0, theta_y: 0.0, theta_y_dot: 0.0}
    inputs: {command: controller.command}
  sensor:
    service: cmg_sensor
    inputs: {state: plant.state}
  controller:
    service: cmg_pd
    kp: 0.04
    kd: 0.4
    inputs: {measurement: sensor.measurement}
  recorder:
    service: recorder
metrics:
  settle_radius: 1.0e-5
