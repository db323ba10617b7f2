# Live swap between the C++ law and its Python re-implementation: the CMG initial-state case
# with the C++ cmg_time_optimal active and the Python one (cmg_time_optimal.py) as a shadowing
# standby; at 1 s the Python law takes over, at 2 s the C++ law takes back. Both compute the
# same bits, so the plant's recording is byte-identical to cmg_initial_state's.
#   ./build/bin/cosim run deploy/scenarios/cmg_python_swap.yaml
# Failover to the Python standby: --set swaps=[], then kill the active controller
# (cosim kill RUN_DIR --participant controller --signal KILL).
name: cmg_python_swap
description: CMG initial-state case, swapped C++ -> Python law at 1 s and back at 2 s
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
  controller_py:
    service: python
    role: controller
    standby: true
    script: ../../controller_services/cmg_time_optimal/python/cmg_time_optimal.py
    inputs: {measurement: sensor.measurement}
    outputs: {command: CmgCommand}
  recorder:
    service: recorder
swaps:
  - {at: 1s, role: controller, to: controller_py}
  - {at: 2s, role: controller, to: controller}
faults:
  lease: 1s
  step_deadline: 10s
  policy: failover
metrics:
  settle_radius: 1.0e-5
