# Live swap: the CMG initial-state case (NASA CR-66904 section IV-D) with a standby controller.
# controller_b runs the same law in shadow mode (its command is recorded in
# controller_b.command.csv, marked shadow, never consumed) and becomes the active controller at
# t = 1 s (step 200). The plant's recording is byte-identical to the run without the swap:
#   cosim run deploy/scenarios/cmg_swap.yaml --set swaps=[]
# Swap to another law instead:   --set controller_b.service=cmg_time_energy
# Or swap by hand while it runs: cosim swap RUN_DIR --role controller --to controller_b
name: cmg_swap
description: CMG initial-state case, controller swapped to a standby instance at 1 s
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
    shadow: true
    inputs: {measurement: sensor.measurement}
  recorder:
    service: recorder
swaps:
  - {at: 1s, role: controller, to: controller_b}
metrics:
  settle_radius: 1.0e-5
