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
  clang libclang-rt-14-dev
