# cmg_initial_state with the plant as an FMI 2.0 co-simulation FMU (docs/fmu.md): the
# project's CMG plant model built as build/fmu/cmg_plant.fmu. It runs the same model code as
# cmg_plant, so the recording is byte-identical to cmg_initial_state's. `fmu:` is relative to
# this file's directory, and, as no cmg_plant.fmu is there, to <build>/fmu/.
name: cmg_fmu_plant
description: initial platform error driven to zero by the time-optimal law, plant as an FMU
step: 5ms
duration: 3s
seed: 1
participants:
  plant:
    service: fmu
    fmu: cmg_plant.fmu
    outputs: {state: CmgState}
    parameters:
      initial_state.theta_x: 7.5e-4
      model: 0  # simplified (eq. 23)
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
