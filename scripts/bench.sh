#!/usr/bin/env bash
# The renderer benchmark with its peer: installs POV-Ray 3.7 from Debian, builds blobtex
# (Release), and runs `blobtex bench render --povray`, which renders every scene with blobtex
# and with POV-Ray in the same run. Results: stdout (Markdown) and build/bench-render.json.
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
command -v povray >/dev/null || { $SUDO apt-get update && $SUDO apt-get install -y --no-install-recommends povray; }
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build/release
./build/release/blobtex bench render --povray --json build/bench-render.json "$@"
