# Issue 18: tendon_targets.yaml with a standby planner. planner_b plans with the memo's
# conjugate gradient (chapter 4) beside the active Gauss-Newton planner, as a shadow: it gets
# the same states and targets and publishes its plans marked as a standby's. At 1 s, between
# the first and the second target, the role `planner` is swapped to planner_b: the second and
# third moves run the memo's plans, with no gap in the regulator's commands. With the failover
# policy (faults below), killing `planner` instead promotes planner_b at once.
#   --set swaps=[]   no scheduled swap (kill the planner and watch the failover)
name: tendon_targets_swap
description: three moves; the planner swapped from fast to memo between the first two
step: 5ms
duration: 4.5s
seed: 1
participants:
  plant:
    service: tendon_plant
    model: full
    initial_state: {theta: 0.0, phi: 0.0, psi: 0.0}
    on_domain_violation: continue
    inputs: {command: controller.command}
  targets:
    service: tendon_target_schedule
    schedule:
      - {at: 0s, alpha: 30, beta: 45, psi: 0}
      - {at: 1.5s, alpha: 20, beta: 135, psi: 0}
      - {at: 3s, alpha: 10, beta: 270, psi: 0}
  planner:
    service: tendon_planner
    role: planner
    planner: fast
    inputs: {state: plant.state, target: targets.target}
  planner_b:
    service: tendon_planner
    role: planner
    standby: true
    shadow: true
    planner: memo
    inputs: {state: plant.state, target: targets.target}
  controller:
    service: tendon_plan_executor
    role: controller
    inputs: {state: plant.state, plan: planner.plan}
  recorder:
    service: recorder
    record: [plant.state, targets.target, planner.plan, planner_b.plan, controller.command]
swaps:
  - {at: 1s, role: planner, to: planner_b}
faults:
  lease: 1s
  step_deadline: 10s
  policy: failover
