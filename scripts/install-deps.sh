#!/usr/bin/env bash
# Installs every build, test and run-time dependency of blobtex from Debian 12 packages.
# Safe to run twice; uses sudo when not run as root.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends \
  g++ cmake ninja-build pkg-config clang-format \
  libyaml-cpp-dev libcli11-dev libglm-dev libstb-dev nlohmann-json3-dev \
  libtbb-dev libopenexr-dev libgtest-dev libgmock-dev \
  libopenvdb-dev libboost-iostreams-dev libtinygltf-dev \
  clang libclang-rt-14-dev libcpp-httplib-dev chromium \
  python3 python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
# From the npm registry into the ignored .tools/ folder, in one install (npm removes what a
# later --no-save install does not name): the Khronos glTF-Validator, which the mesh tests run
# on every exported glTF, and playwright-core, which drives Debian's Chromium in the live
# explorer's browser test (tests/browser/).
if ! command -v node > /dev/null || ! command -v npm > /dev/null; then
  $SUDO apt-get install -y --no-install-recommends nodejs npm
fi
cd "$(dirname "$0")/.."
if [ ! -f .tools/node_modules/gltf-validator/package.json ] ||
   [ ! -f .tools/node_modules/playwright-core/package.json ]; then
  npm install --prefix .tools --no-audit --no-fund --no-save gltf-validator@2.0.0-dev.3.10 \
    playwright-core@1.66.0
fi
