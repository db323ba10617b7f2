# MIT AI Memo 617, Table 2-1: the tendon arm from rest under a step of 4 A on I2 and I4
# (I1 = I3 = 0), sampled every 10 ms to 180 ms. `--set plant.model=reduced` gives Table 2-1(b).
# The memo's own rows run into tendons that would have to push (F < 0) from 140-160 ms: the
# scenario continues past them (and the plant logs them), as the memo's program did.
name: tendon_step
description: Table 2-1 step response, constant currents [0, 4, 0, 4] A
step: 5ms
duration: 185ms
seed: 1
participants:
  plant:
    service: tendon_plant
    model: full
    input: current
    initial_state: {theta: 0.0, phi: 0.0, psi: 0.0}
    on_domain_violation: continue
    inputs: {command: controller.command}
  controller:
    service: tendon_constant_current
    currents: [0, 4, 0, 4]
  recorder:
    service: recorder
