#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (once: already-installed packages are
# skipped, so the ~1.4 GB libsundials-dev/PETSc/MPI download happens only on a bare machine),
# then configures and builds into ./build (every executable lands in build/bin).
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake git pkg-config
  libfastrtps-dev fastddsgen          # Fast DDS 2.9 + its IDL compiler
  cyclonedds-dev cyclonedds-tools     # Cyclone DDS 0.10 (C API) + idlc
  libsundials-dev                     # CVODE
  libeigen3-dev
  coinor-libipopt-dev                 # Ipopt: the tendon T_min cross-check (a test only)
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox                         # plots
  python3-pandas python3-matplotlib   # the README's Python snippet (tested: readme_python_test)
  libzstd-dev zlib1g-dev              # recording.mcap: zstd chunks, CRC32
  openssl                             # cosim pki: keys, certificates, S/MIME signatures
  python3-dev python3-numpy pybind11-dev  # the `cosim` Python module (service: python)
  libzip-dev libtinyxml2-dev zip      # FMI 2.0 FMUs (service: fmu): unzip, modelDescription.xml
  procps iproute2 coreutils
  ethtool                             # the network test bed (deploy/netns): offload off
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "[setup] installing: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "[setup] all Debian packages present"
fi

BUILD_DIR="${BUILD_DIR:-build}"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$BUILD_DIR" -j"$(nproc)"
