#!/usr/bin/env bash
# What the artist's features cost: each gallery scene (examples/scenes/) rendered as it is and
# as its "plain" twin — no ground, no sky, one hard point light — in the same run, whole
# process (`blobtex render`, timed with /usr/bin/time), and the ratio. Builds blobtex (Release)
# first. Extra arguments go to both renders (e.g. --threads 2 --width 320 --height 240).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release --target blobtex_cli >/dev/null
mkdir -p build/bench-look
printf '| scene | with ground, sky, soft lights (s) | plain (s) | ratio | rays per camera ray |\n|---|---|---|---|---|\n'
for scene in snowman ring cup; do
  src="examples/scenes/$scene.yaml" plain="build/bench-look/$scene-plain.yaml"
  # Drop the sky, the ground and the lights block; light the twin with one hard point light.
  awk '/^(sky|ground):/ {next} /^lights:/ {skip=1; print "lights: [{position: [5, 8, 6]}]"; next}
       skip && /^  - / {next} {skip=0; print}' "$src" >"$plain"
  declare -A seconds rays
  for variant in "$src" "$plain"; do
    stats="build/bench-look/$(basename "$variant" .yaml).json"
    start=$(date +%s.%N)
    ./build/release/blobtex render "$variant" -o build/bench-look/out.png -q --stats "$stats" "$@"
    end=$(date +%s.%N)
    seconds[$variant]=$(awk -v a="$start" -v b="$end" 'BEGIN {print b - a}')
    rays[$variant]=$(grep -o '"rays": [0-9]*' "$stats" | grep -o '[0-9]*$')
    camera=$(grep -o '"camera_rays": [0-9]*' "$stats" | grep -o '[0-9]*$')
    rays[$variant]=$(awk -v r="${rays[$variant]}" -v c="$camera" 'BEGIN {printf "%.2f", r / c}')
  done
  printf '| %s | %.2f | %.2f | %.2f | %s vs %s |\n' "$scene" "${seconds[$src]}" \
    "${seconds[$plain]}" "$(awk -v a="${seconds[$src]}" -v b="${seconds[$plain]}" 'BEGIN {print a / b}')" \
    "${rays[$src]}" "${rays[$plain]}"
done
