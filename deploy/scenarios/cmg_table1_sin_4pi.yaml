# Table I of NASA CR-66904: disturbance 'sin_4pi' about x, time-optimal law (eqs. 38-41 + 26);
# the report lists the maximum theta_y deviation caused by coupling. The report gives no step
# size or run length: ours are 1 ms steps over 4s (the step case stops at 1.9 s, before the
# middle gimbal, absorbing the step's momentum, leaves +-0.05 rad).
name: cmg_table1_sin_4pi
description: Table I case sin_4pi
step: 1ms
duration: 4s
seed: 1
participants:
  plant:
    service: cmg_plant
    model: simplified
    inputs: {command: controller.command, disturbance: disturbance.torque}
  sensor:
    service: cmg_sensor
    delay_steps: 0
    inputs: {state: plant.state}
  controller:
    service: cmg_time_optimal
    inputs: {measurement: sensor.measurement}
  disturbance:
    service: cmg_disturbance
    preset: sin_4pi
  recorder:
    service: recorder
    record: [plant.state, controller.command, disturbance.torque]
