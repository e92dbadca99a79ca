#!/usr/bin/env bash
# The renderer benchmark with its peer: installs POV-Ray 3.7 from Debian, builds blobtex
# (Release), and runs `blobtex bench render --povray`, which renders every scene with blobtex
# and with POV-Ray in the same run. Results: stdout (Markdown) and build/bench-render.json.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/povray-build.sh
./build/release/blobtex bench render --povray --json build/bench-render.json "$@"
