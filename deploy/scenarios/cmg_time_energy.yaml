# NASA CR-66904 section IV-E: the time + energy law, the time-optimal switching curves with a
# dead zone whose width grows with the weighting k_bar (s/(ft-lb)); k_bar = 0 is the
# time-optimal law. From (x1, x2) = (7.5e-4 rad, 0). `cosim study energy` sweeps k_bar.
name: cmg_time_energy
description: time + energy law with dead zone, k_bar = 0.1
step: 1ms
duration: 4s
seed: 1
participants:
  plant:
    service: cmg_plant
    model: simplified
    initial_state: {theta_x: 7.5e-4}
    inputs: {command: controller.command}
  sensor:
    service: cmg_sensor
    inputs: {state: plant.state}
  controller:
    service: cmg_time_energy
    k_bar: 0.1
    inputs: {measurement: sensor.measurement}
  recorder:
    service: recorder
    record: [plant.state, controller.command, plant.saturation]
metrics:
  settle_radius: 1.0e-5
