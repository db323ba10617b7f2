# tendon_move.yaml with the memo's further-work item 7.2, 1b: the controller sees only angle
# measurements; a tendon_sensor channel passes (theta, phi, psi) and replaces the velocities by
# backward differences of the measured angles, (q_k - q_{k-1}) / h. Phase 1 is open loop and
# unaffected; the LQR of phase 2 (eq. 6.3) runs on the estimated velocities.
#   --set sensor.velocity=measured   the same loop with the plant's true velocities
#   --set sensor.delay_steps=1       angles one step (5 ms) late as well
name: tendon_move_sensor
description: two-phase move to (30, 45, 0) deg with backward-difference velocity estimates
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
  sensor:
    service: tendon_sensor
    velocity: backward_difference
    inputs: {state: plant.state}
  controller:
    service: tendon_two_phase
    mode: online
    target: {alpha: 30, beta: 45, psi: 0}
    inputs: {state: sensor.measurement}
  recorder:
    service: recorder
metrics: {settle_radius: 0.01}
