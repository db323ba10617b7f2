#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (labels: unit, reference,
# integration). Extra arguments go to ctest (e.g. -L unit).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
BUILD_DIR="${BUILD_DIR:-build}"
# Fast DDS leaves /dev/shm/fastrtps_* segments after a kill -9 (we run UDP only, but clean up
# anyway in case a user profile enabled shared memory).
rm -f /dev/shm/fastrtps_* /dev/shm/sem.fastrtps_* 2>/dev/null || true
exec ctest --test-dir "$BUILD_DIR" --output-on-failure "$@"
