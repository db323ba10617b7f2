# Beyond the report (section IV-F leaves delay aside): the time-optimal law with a 20 ms sensor
# delay at a 1 ms step. The late switching turns the approach into a limit cycle;
# `cosim study delay` sweeps the delay (0, 1, 2, 5, 10, 20, 30, 50 ms).
name: cmg_delay
description: time-optimal law with a 20 ms sensor delay
step: 1ms
duration: 6s
seed: 1
participants:
  plant:
    service: cmg_plant
    model: simplified
    initial_state: {theta_x: 7.5e-4}
    inputs: {command: controller.command}
  sensor:
    service: cmg_sensor
    delay_steps: 20
    buffer_steps: 1024
    inputs: {state: plant.state}
  controller:
    service: cmg_time_optimal
    inputs: {measurement: sensor.measurement}
  recorder:
    service: recorder
    record: [plant.state, sensor.measurement, controller.command]
metrics:
  settle_radius: 1.0e-5
  after: 4.0
