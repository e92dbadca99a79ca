#!/usr/bin/env bash
# The mesh benchmark with its peer: installs Blender 3.4 from Debian (and NumPy, which its glTF
# importer needs), builds blobtex (Release), and runs `blobtex bench mesh --blender`, which
# meshes every model with blobtex and the points with Blender's metaball polygonizer in the
# same run, then imports two of blobtex's .glb files into Blender. Results: stdout (Markdown)
# and build/bench-mesh.json.
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
if ! command -v blender > /dev/null; then
  $SUDO apt-get update
  $SUDO DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends blender python3-numpy
fi
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
ninja -C build/release blobtex_cli > /dev/null
./build/release/blobtex bench mesh --blender scripts/blender_peer.py --json build/bench-mesh.json "$@"
