# The demo: NASA CR-66904 control moment gyro rejecting a 25 ft-lb step disturbance about x
# with the suboptimal time-optimal law, eqs. (38)-(41) + (26). The gimbals absorb the step's
# momentum (theta2 drifts at M_x/H = 0.025 rad/s), so the run spans 1.9 s: the inner gimbals
# stay within the report's expected +-0.05 rad.
name: cmg_step
description: 25 ft-lb step about x, time-optimal law (NASA CR-66904 section IV-D, Fig. 2a)
step: 5ms
duration: 1.9s
seed: 1
participants:
  plant:
    service: cmg_plant
    model: simplified
    initial_state: {theta_x: 0.0, theta_y: 0.0}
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
    preset: step25
  recorder:
    service: recorder
metrics:
  settle_radius: 1.0e-5
