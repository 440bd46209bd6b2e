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
  python3-pytest python3-venv python3-setuptools python3-wheel  # python/: tests, offline pip install into a venv
  slurm-wlm munge  # the Slurm route's test starts a single-node cluster (tests/family/slurm_route.sh)
  emscripten  # the web viewer's runtime as WebAssembly (viewer/, optional `viewer` target)
  chromium    # headless browser tests (tests/browser, label `browser`)
)
# Not installed: blender (528 MB) for the optional test blender.reads_runtime_glbs (label
# `blender`, reported as skipped without it): `apt-get install blender` enables it.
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

# npm tools, pinned in tools/package.json: the Khronos glTF validator (tools/validate_gltf.js wraps
# it), three.js (the web viewer and the GLB browser test) and playwright-core (drives Debian's
# Chromium; it never downloads a browser).
for m in gltf-validator three playwright-core; do
  if [ ! -d "tools/node_modules/$m" ]; then
    (cd tools && npm install --no-audit --no-fund --silent)
    break
  fi
done
echo "setup: done"
