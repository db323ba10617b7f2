# NASA CR-66904 section IV-C: the outer gimbal alone controls the z axis,
# u3 = -beta sgn[x5 + x6|x6|/(2 delta)], delta = I beta / I_z = 1.134e-4 rad/s^2, u1 = u2 = 0.
# From (x5, x6) = (0, 1.2e-3 rad/s) the closed form gives t_f = (1 + sqrt 2) b / delta = 25.54 s
# (the report prints 25.5 s). The closed form ignores the |theta3_dot| <= 20 deg/s limit (the
# outer gimbal reaches about 1.9 rad/s here), so the plant's limits are off in this scenario;
# `--set plant.limits=true` shows what the limit does to it.
name: cmg_outer_gimbal
description: outer-gimbal z-axis bang-bang law, report example (0, 1.2e-3 rad/s)
step: 5ms
duration: 30s
seed: 1
participants:
  plant:
    service: cmg_plant
    model: simplified
    limits: false
    initial_state: {theta_z: 0.0, theta_z_dot: 1.2e-3}
    inputs: {command: controller.command}
  sensor:
    service: cmg_sensor
    inputs: {state: plant.state}
  controller:
    service: cmg_outer_gimbal
    inputs: {measurement: sensor.measurement}
  recorder:
    service: recorder
    record: [plant.state, controller.command]
