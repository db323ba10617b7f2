# The catalog entry of cmg_linear_plant (cosim/core/service_file.hpp). A plant: its command is
# not direct feedthrough (the state of step k does not depend on the command of step k), and it
# does its work in update(k).
name: cmg_linear_plant
description: "SDK example: the CMG platform of eq. (23) linearized about zero gimbal angles"
inputs:
  command: {type: CmgCommand, feedthrough: false}
outputs:
  state: CmgState
settings:
  initial_state: {kind: mapping, help: "theta_x, theta_y (rad); the rest starts at 0"}
has_update: true
