#!/usr/bin/env bash
# Remakes docs/figures/fig7.png (Figure 7: zonenschein-global, zonenschein-per-primitive, the
# paper's field mapping, direct, and POV-Ray 3.7's image-mapped blob of the same model):
# installs POV-Ray from Debian when missing, builds blobtex (Release) and runs
# `blobtex figure fig7` (extra arguments go to it, e.g. --width 360 --height 480); then Figures 8
# and 9 (the coffee cup and the seashell, at their scenes' 1024×768, 4 spp) and the gallery
# scenes in examples/scenes/ to docs/figures/.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/povray-build.sh
mkdir -p docs/figures
./build/release/blobtex figure fig7 -o docs/figures/fig7.png "$@"
for figure in fig8 fig9; do
  ./build/release/blobtex figure "$figure" -o "docs/figures/$figure.png"
done
# The gallery of the README: the example scenes with ground, sky, soft lights and auto framing.
for scene in snowman ring cup blend-width uv-layout; do
  ./build/release/blobtex render "examples/scenes/$scene.yaml" -o "docs/figures/$scene.png" -q
done
