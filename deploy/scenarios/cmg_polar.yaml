# NASA CR-66904 section IV-G and appendix: the polar-coordinate feedback law (Table A-2, the
# general case, with the Figure A-1 switch at psi = +-pi/6) on the eq. (23) plant, from an
# error on both axes. `--set controller.region=circular` for the circular control region,
# `--set controller.table=reduced` for Table A-1.
name: cmg_polar
description: polar-coordinate feedback law, Table A-2, square region
step: 1ms
duration: 3s
seed: 1
participants:
  plant:
    service: cmg_plant
    model: simplified
    initial_state: {theta_x: 7.5e-4, theta_y: 3.0e-4}
    inputs: {command: controller.command}
  sensor:
    service: cmg_sensor
    inputs: {state: plant.state}
  controller:
    service: cmg_polar
    region: square
    table: general
    inputs: {measurement: sensor.measurement}
  recorder:
    service: recorder
    record: [plant.state, controller.command]
metrics:
  settle_radius: 1.0e-5
