#!/usr/bin/env bash
# Installs everything isoquad needs on a fresh Debian 12 machine. Idempotent: packages already
# present are skipped by apt, and npm tools are installed once into tools/node_modules.
set -euo pipefail
cd "$(dirname "$0")/.."

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

packages=(
  build-essential cmake ninja-build pkg-config git clang lld libclang-rt-14-dev
  libeigen3-dev libopenmesh-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libflatbuffers-dev flatbuffers-compiler
  libtinygltf-dev nlohmann-json3-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev libnlopt-cxx-dev
  # CAD input (builder/mesh/cad); OpenCASCADE's CMake targets name libtbb.so, hence libtbb-dev
  libocct-data-exchange-dev libocct-modeling-algorithms-dev libocct-modeling-data-dev libocct-foundation-dev libtbb-dev
  python3-gmsh python3-numpy python3-sklearn python3-matplotlib
  slurm-wlm munge  # the Slurm route's test starts a single-node cluster (tests/family/slurm_route.sh)
)
# The machine may already carry a Node.js with its own npm (which conflicts with Debian's npm).
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: Debian packages already installed"
fi

# Khronos glTF validator (a library; tools/validate_gltf.js wraps it) for the glTF tests.
if [ ! -d tools/node_modules/gltf-validator ]; then
  (cd tools && npm install --no-audit --no-fund --silent gltf-validator@2.0.0-dev.3.10)
fi
echo "setup: done"
