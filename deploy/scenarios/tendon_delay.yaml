# Delay experiments on the MIT tendon arm (AI Memo 617): the full arm held at upright,
# (alpha, beta, psi) = (0, 0, 0), by the LQR regulator of eq. (6.3), from theta = 0.02 rad,
# with a sensor channel and an actuator channel in the loop. Both are ideal by default (the run
# is then bit for bit the run without them); impair either, e.g.
#   --set actuator.delay=12.5ms            the currents act 2.5 steps late (inside a step)
#   --set sensor.delay=7.5ms               the regulator sees x(t - 7.5 ms)
#   --set sensor.jitter.distribution=uniform --set sensor.jitter.min=0ms --set sensor.jitter.max=4ms
#   --set actuator.loss.model=bernoulli --set actuator.loss.p=0.1 --set actuator.on_loss=hold
#   --set controller.target.alpha=10      another target, as in the other tendon scenarios
name: tendon_delay
description: LQR regulator at upright with a sensor and an actuator channel in the loop
step: 5ms
duration: 3s
seed: 1
participants:
  plant:
    service: tendon_plant
    model: full
    initial_state: {theta: 0.02, phi: 0.0, psi: 0.0}
    inputs: {command: actuator.command}
  sensor:
    service: tendon_sensor
    inputs: {state: plant.state}
  controller:
    service: tendon_lqr_regulator
    target: {alpha: 0, beta: 0, psi: 0}
    inputs: {state: sensor.measurement}
  actuator:
    service: tendon_actuator
    inputs: {command: controller.command}
  recorder:
    service: recorder
