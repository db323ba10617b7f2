#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (labels: unit, reference,
# integration, docs). Extra arguments go to ctest (e.g. -L unit).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
BUILD_DIR="${BUILD_DIR:-build}"
# No machine-wide clean-up here: the machine is shared, and our DDS configs run UDP only
# (deploy/dds), so our runs leave no /dev/shm segments of their own to remove.
exec ctest --test-dir "$BUILD_DIR" --output-on-failure "$@"
