# Issue 18: the move of tendon_move.yaml with the planner and the regulator as separate
# processes, the split of AI Memo 617 section 6.4 (a slow planner feeding a fast regulator).
# The planner (role planner) plans the time-optimal open loop (chapters 3-4) and the LQR of eq.
# (6.3) for the target from the arm's state at t = 0 and sends them as one TendonPlan on its
# event port `plan`; the executor (role controller) runs phase 1 from the step the plan
# arrives, then the LQR. The target is (alpha, beta, psi) = (30, 45, 0) deg, Figure 4-1's.
# With planning_delay 0 the plant recording is byte-identical to tendon_move.yaml's (online
# mode); with a delay the executor holds the arm upright until the plan arrives:
#   --set planner.planning_delay=50ms
#   --set planner.planner=memo      the memo's conjugate gradient instead of Gauss-Newton
name: tendon_move_planner
description: two-phase move to (alpha, beta, psi) = (30, 45, 0) deg, planner and regulator apart
step: 5ms
duration: 2s
seed: 1
participants:
  plant:
    service: tendon_plant
    model: full
    initial_state: {theta: 0.0, phi: 0.0, psi: 0.0}
    on_domain_violation: continue  # as in tendon_move.yaml: a tendon goes slack in phase 1
    inputs: {command: controller.command}
  planner:
    service: tendon_planner
    role: planner
    target: {alpha: 30, beta: 45, psi: 0}
    planning_delay: 0s
    inputs: {state: plant.state}
  controller:
    service: tendon_plan_executor
    role: controller
    inputs: {state: plant.state, plan: planner.plan}
  recorder:
    service: recorder
metrics: {settle_radius: 0.01}
