#!/usr/bin/env bash
# Installs what is missing, builds, and runs the demo: the NASA CMG rejecting a 25 ft-lb step
# disturbance about x with the time-optimal law, as five processes over DDS.
# Extra arguments go to `cosim run` (e.g. --dds mixed, --set sensor.delay_steps=4).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
BUILD_DIR="${BUILD_DIR:-build}"
exec "$BUILD_DIR/bin/cosim" run deploy/scenarios/cmg_step.yaml --out runs/cmg_step "$@"
