# The CMG initial-state case (cmg_initial_state.yaml: the same participants, names and settings)
# placed on three hosts of the network test bed (deploy/netns/testbed up --hosts 3): run the
# orchestrator on host 1,
#   deploy/netns/testbed up --hosts 3
#   deploy/netns/testbed exec 1 build/bin/cosim run deploy/scenarios/cmg_multihost.yaml --out runs/mh
# and it starts the plant and the sensor on host 2, the controller on host 3 (through each host's
# `launch` prefix), the recorder beside itself. DDS discovers by unicast between the hosts'
# addresses (the test bed has no multicast); the recording is byte-identical to the one-host run.
# For real machines, give each host its address and `launch: ssh user@machine` (the executables
# at the same path there, the run directory on a shared file system).
name: cmg_multihost
description: the initial-state case with orchestrator, plant and controller on three hosts
step: 5ms
duration: 3s
seed: 1
hosts:
  h1: {address: 10.77.0.1, launch: ip netns exec cosimtb-h1}
  h2: {address: 10.77.0.2, launch: ip netns exec cosimtb-h2}
  h3: {address: 10.77.0.3, launch: ip netns exec cosimtb-h3}
participants:
  plant:
    service: cmg_plant
    host: h2
    model: simplified
    initial_state: {theta_x: 7.5e-4, theta_x_dot: 0.0, theta_y: 0.0, theta_y_dot: 0.0}
    inputs: {command: controller.command}
  sensor:
    service: cmg_sensor
    host: h2
    delay_steps: 0
    inputs: {state: plant.state}
  controller:
    service: cmg_time_optimal
    host: h3
    inputs: {measurement: sensor.measurement}
  recorder:
    service: recorder
metrics:
  settle_radius: 1.0e-5
