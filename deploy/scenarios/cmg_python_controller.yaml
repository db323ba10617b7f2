# The CMG initial-state case (cmg_initial_state.yaml) with the controller written in Python:
# controller_services/cmg_time_optimal/python/cmg_time_optimal.py re-implements the C++ law
# cmg_time_optimal with the same floating-point operations, so this run's recording is
# byte-identical to cmg_initial_state's (tests/integration/python_participant_test.cpp).
#   ./build/bin/cosim run deploy/scenarios/cmg_python_controller.yaml
# `script:` is relative to this file's directory; see docs/python.md.
name: cmg_python_controller
description: initial platform error driven to zero by the time-optimal law in Python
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
    service: python
    script: ../../controller_services/cmg_time_optimal/python/cmg_time_optimal.py
    inputs: {measurement: sensor.measurement}
    outputs: {command: CmgCommand}
  recorder:
    service: recorder
metrics:
  settle_radius: 1.0e-5
