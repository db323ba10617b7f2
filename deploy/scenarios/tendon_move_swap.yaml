# Live swap during a two-phase move: tendon_move.yaml with a standby controller_b configured for
# ANOTHER target, which takes over at t = 0.1 s, in the middle of phase 1 (the open loop ends at
# 0.225 s). The outgoing controller hands over its state (phase, command time, open-loop cell,
# target: TwoPhaseSupervisor::export_state()); controller_b imports it, plans for the handed-over
# target and continues the same cell, so the plant's recording is byte-identical to the run
# without the swap:
#   cosim run deploy/scenarios/tendon_move_swap.yaml --set swaps=[]
name: tendon_move_swap
description: two-phase move to (30, 45, 0) deg, controller swapped mid phase 1 with state handover
step: 5ms
duration: 2s
seed: 1
participants:
  plant:
    service: tendon_plant
    model: full
    initial_state: {theta: 0.0, phi: 0.0, psi: 0.0}
    on_domain_violation: continue  # as tendon_move.yaml
    inputs: {command: controller.command}
  controller:
    service: tendon_two_phase
    role: controller
    mode: online
    target: {alpha: 30, beta: 45, psi: 0}
    inputs: {state: plant.state}
  controller_b:
    service: tendon_two_phase
    role: controller
    standby: true
    shadow: true
    mode: online
    target: {alpha: 10, beta: 200, psi: 0}
    inputs: {state: plant.state}
  recorder:
    service: recorder
    record: [plant.state, controller.command, controller_b.command]
swaps:
  - {at: 100ms, role: controller, to: controller_b}
metrics: {settle_radius: 0.01}
