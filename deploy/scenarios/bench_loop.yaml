# The benchmark loop of `cosim bench`: orchestrator + plant + sensor + controller as four
# processes, recording off. Duration is set by the bench (--set duration=...).
name: bench_loop
step: 5ms
duration: 100s
participants:
  plant:
    service: cmg_plant
    initial_state: {theta_x: 5.0e-4}
    inputs: {command: controller.command}
  sensor:
    service: cmg_sensor
    inputs: {state: plant.state}
  controller:
    service: cmg_time_optimal
    inputs: {measurement: sensor.measurement}
