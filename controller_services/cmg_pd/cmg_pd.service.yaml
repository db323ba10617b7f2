# The catalog entry of cmg_pd (cosim/core/service_file.hpp): what `cosim validate`, the
# orchestrator and every participant know of the service. Installed into <build>/services/.
name: cmg_pd
description: "SDK example: a PD law on the CMG platform through eqs. (26), (27), (40), (41)"
inputs:
  measurement: {type: CmgMeasurement, feedthrough: true}
outputs:
  command: CmgCommand
settings:
  kp: {kind: number, help: "proportional gain, 1/s^2 (default 0.04)"}
  kd: {kind: number, help: "derivative gain, 1/s (default 0.4: critically damped)"}
