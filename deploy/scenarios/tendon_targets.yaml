# Issue 18: several moves in one run. A target schedule (participant `targets`) sends set-point
# commands as events; the planner plans each from the arm's state when it arrives (at rest near
# the previous target), and the executor runs each plan from the step it arrives. Every target
# and every plan is recorded once (targets.target.csv, planner.plan.csv, with the currents in
# planner.plan.cells.csv). Replace the schedule with, e.g.:
#   --set 'targets.schedule=[{at: 0s, alpha: 20, beta: 120, psi: 0}, {at: 1s, alpha: 10, beta: 0, psi: 0}]'
# and study planning latency with --set planner.planning_delay=20ms (50ms, 100ms).
name: tendon_targets
description: three moves (0, 1.5 and 3 s) planned by a planner process, run by the regulator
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
    planning_delay: 0s
    inputs: {state: plant.state, target: targets.target}
  controller:
    service: tendon_plan_executor
    role: controller
    inputs: {state: plant.state, plan: planner.plan}
  recorder:
    service: recorder
