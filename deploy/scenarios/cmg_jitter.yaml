# The CMG initial-state case (NASA CR-66904 section IV-D, Table II: x1 = 7.5e-4 rad) with the
# platform sensor on a jittery, lossy network (the section IV-F concern): every measurement
# takes 0.5 ms plus an exponential delay of mean 3 ms (so it usually misses the 5 ms step it
# was taken for), and losses come in bursts (Gilbert-Elliott: 2 % chance to enter a bad state,
# mean burst of 1 / 0.3 = 3.3 samples; 6 % of the samples lost in the long run). A lost sample
# leaves the last measurement in place (on_loss: hold). Every draw is in sensor.draws.csv; the
# same seed gives the same run, byte for byte, on either DDS vendor.
name: cmg_jitter
description: time-optimal law with a jittery, lossy platform sensor
step: 5ms
duration: 3s
seed: 1
participants:
  plant:
    service: cmg_plant
    model: simplified
    initial_state: {theta_x: 7.5e-4, theta_x_dot: 0.0, theta_y: 0.0, theta_y_dot: 0.0}
    inputs: {command: controller.command}
  sensor:
    service: cmg_sensor
    jitter: {distribution: exponential, mean: 3ms, offset: 0.5ms}
    loss: {model: gilbert_elliott, p_good_to_bad: 0.02, p_bad_to_good: 0.3}
    on_loss: hold
    inputs: {state: plant.state}
  controller:
    service: cmg_time_optimal
    inputs: {measurement: sensor.measurement}
  recorder:
    service: recorder
metrics:
  settle_radius: 1.0e-5
