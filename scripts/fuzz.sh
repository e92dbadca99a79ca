#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz (Clang, AddressSanitizer and
# UndefinedBehaviorSanitizer) and runs each for SECONDS (default 60): the scene parser, the
# pipeline a user runs on a scene (probes with every mapping, an 8×8 render, a coarse mesh), and the bulk-data
# and texture readers. An input taking over 5 s (15 s for the pipeline) is a finding, like a
# crash or a sanitizer report: the script then fails and leaves the input in
# build/fuzz/artifacts/ (turn it into a regression test). The pipeline does a user's set-up for
# its model (framing grid, auxiliary fits, compiled fields) under ASan, UBSan and coverage, some
# 20× slower than a release build: a seashell of 150 primitives took 2 s here and over 5 s on a
# CI machine three times slower, while a real blow-up (an exponential clique search, a lattice
# without bound) runs for minutes. Corpora grow in build/fuzz/corpus/, seeded from tests/fuzz/corpus/ and, for
# scenes, the built-in examples. With FUZZ_SEED set (CI sets 1) the inputs are the same on every
# run, so that a finding is the code's and not the luck of the draw; FUZZ_RUNS then caps each
# harness's inputs (the time limit still applies).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
extra=()
[ -n "${FUZZ_SEED:-}" ] && extra+=(-seed="$FUZZ_SEED")
[ -n "${FUZZ_RUNS:-}" ] && extra+=(-runs="$FUZZ_RUNS")
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DBLOBTEX_FUZZ=ON -DBLOBTEX_BUILD_TESTS=OFF >/dev/null
cmake --build build/fuzz -j "$jobs" --target fuzz_scene_parser fuzz_scene_pipeline fuzz_readers \
  blobtex_cli
mkdir -p build/fuzz/artifacts build/fuzz/corpus/scene build/fuzz/corpus/readers
cp -n tests/fuzz/corpus/scene/* build/fuzz/corpus/scene/
cp -n tests/fuzz/corpus/readers/* build/fuzz/corpus/readers/
for name in $(build/fuzz/blobtex examples | awk '{print $1}'); do
  build/fuzz/blobtex examples "$name" > "build/fuzz/corpus/scene/example-$name.yaml"
done
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# First the inputs earlier runs found (tests/fuzz/regressions/HARNESS-*), each once.
for harness in scene_parser scene_pipeline readers; do
  found=(tests/fuzz/regressions/"$harness"-*)
  [ -e "${found[0]}" ] || continue
  "build/fuzz/fuzz_$harness" -timeout=15 -rss_limit_mb=2048 "${found[@]}" \
    >"build/fuzz/$harness-regressions.log" 2>&1 ||
    { tail -n 40 "build/fuzz/$harness-regressions.log"; echo "fuzz_$harness: a regression"; exit 1; }
  echo "fuzz_$harness: ${#found[@]} regression inputs pass"
done
for harness in scene_parser scene_pipeline readers; do
  corpus=build/fuzz/corpus/scene
  [ "$harness" = readers ] && corpus=build/fuzz/corpus/readers
  log="build/fuzz/$harness.log"
  timeout=5
  [ "$harness" = scene_pipeline ] && timeout=15
  echo "fuzz_$harness: ${seconds} s on $corpus"
  if ! "build/fuzz/fuzz_$harness" -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb=2048 \
      -max_len=8192 -print_final_stats=1 -artifact_prefix="build/fuzz/artifacts/$harness-" \
      "${extra[@]}" "$corpus" >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "fuzz_$harness: FOUND A CRASH, LEAK OR TIMEOUT (input in build/fuzz/artifacts/)"
    exit 1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  echo "fuzz_$harness: $runs inputs, $rate per second, corpus $(ls "$corpus" | wc -l) files"
done
