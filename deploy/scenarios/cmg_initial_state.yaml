# No disturbance: the time-optimal law drives an initial platform error to zero
# (NASA CR-66904 section IV-D, Figs. 6-7, Table II). Default: (x1, x2) = (7.5e-4 rad, 0).
name: cmg_initial_state
description: initial platform error driven to zero by the time-optimal law
step: 5ms
duration: 3s
seed: 1
participants:
  plant:
    service: cmg_plant
    model: simplified
    initial_state: {theta_x: 7.5e-4, theta_x_dot: 0.0, theta_y: 0.0, theta_y_dot: 0.0}
    inputs: {command: controller.command}
  sensor:
    service: cmg_sensor
    delay_steps: 0
    inputs: {state: plant.state}
  controller:
    service: cmg_time_optimal
    inputs: {measurement: sensor.measurement}
  recorder:
    service: recorder
metrics:
  settle_radius: 1.0e-5
