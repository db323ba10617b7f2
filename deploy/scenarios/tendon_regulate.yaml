# AI Memo 617 chapter 5: the LQR regulator (eq. 6.3) holds the arm at a target; here the target
# of Figure 4-1, (alpha, beta) = (30 deg, 45 deg) = (theta, phi) = (0.3614, 0.3876) rad, from a
# start 0.05 rad away on the full plant. Gains: `tendon_design gains --alpha 30 --beta 45 --psi 0`.
name: tendon_regulate
description: LQR regulator at (alpha, beta, psi) = (30, 45, 0) deg from a nearby start
step: 5ms
duration: 3s
seed: 1
participants:
  plant:
    service: tendon_plant
    model: full
    initial_state: {theta: 0.31, phi: 0.34, psi: 0.05}
    inputs: {command: controller.command}
  controller:
    service: tendon_lqr_regulator
    target: {alpha: 30, beta: 45, psi: 0}
    inputs: {state: plant.state}
  recorder:
    service: recorder
