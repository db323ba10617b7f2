# Failover: the CMG initial-state case with a standby controller and the `failover` policy.
# Kill the active controller (`cosim kill RUN_DIR --participant controller --signal KILL`)
# at any step: the orchestrator notices (process exit, or DDS liveliness within `lease`),
# promotes controller_b with the last handed-over state and grants the unfinished step again.
# The plant had not integrated that step yet, so its recording is byte-identical to a run
# without the fault.
name: cmg_failover
description: CMG initial-state case with a standby controller and the failover policy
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
    role: controller
    inputs: {measurement: sensor.measurement}
  controller_b:
    service: cmg_time_optimal
    role: controller
    standby: true
    inputs: {measurement: sensor.measurement}
  recorder:
    service: recorder
faults:
  lease: 1s
  step_deadline: 10s
  policy: failover
metrics:
  settle_radius: 1.0e-5
