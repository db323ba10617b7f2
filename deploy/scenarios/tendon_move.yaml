# AI Memo 617 chapter 6: the two-phase controller moves the arm from upright rest to a target on
# the full plant. Phase 1 applies the open-loop time-optimal control for the target (section
# 6.2); at its t_f the LQR of eq. (6.3) with the target's u_f and G takes over and holds (section
# 6.4). The target here is (alpha, beta, psi) = (30, 45, 0) deg, the (theta, phi) = (0.3614,
# 0.3876) rad of Figure 4-1.
#   --set controller.mode=table     the memo's coarse regions (tables built on the fly, or
#                                   files given by controller.table / controller.gain_table)
#   --set controller.target.alpha=20 --set controller.target.beta=120 --set controller.target.psi=10
# Metrics (manifest.json): time to enter and stay within 0.01 rad of the target, final error,
# peak currents, saturation time. tendon_move_sensor.yaml: the same with the velocities
# estimated by backward differences of the angles (section 7.2, 1b).
name: tendon_move
description: two-phase move from upright to (alpha, beta, psi) = (30, 45, 0) deg, full plant
step: 5ms
duration: 2s
seed: 1
participants:
  plant:
    service: tendon_plant
    model: full
    initial_state: {theta: 0.0, phi: 0.0, psi: 0.0}
    # The bang-bang phase switches a motor off while the arm swings: its tendon's computed
    # tension goes negative for a while (it would go slack; the model has no slack tendons).
    # As the memo's own program did (Table 2-1), the run continues and the plant logs it.
    on_domain_violation: continue
    inputs: {command: controller.command}
  controller:
    service: tendon_two_phase
    mode: online
    target: {alpha: 30, beta: 45, psi: 0}
    inputs: {state: plant.state}
  recorder:
    service: recorder
metrics: {settle_radius: 0.01}
