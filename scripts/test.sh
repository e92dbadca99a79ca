#!/usr/bin/env bash
# Builds blobtex twice (Release with warnings as errors; Debug with AddressSanitizer and
# UndefinedBehaviorSanitizer) and runs the whole test suite in both, after checking that no
# library file includes a module above its own (scripts/check-layers.sh); then the Python
# module's tests (pytest) and the live explorer's browser test (headless Chromium).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc 2>/dev/null || echo 2)"
bash scripts/check-layers.sh
for variant in release sanitize; do
  if [ "$variant" = release ]; then
    flags=(-DCMAKE_BUILD_TYPE=Release -DBLOBTEX_WERROR=ON)
  else
    flags=(-DCMAKE_BUILD_TYPE=Debug -DBLOBTEX_WERROR=ON -DBLOBTEX_SANITIZE=ON)
  fi
  cmake -S . -B "build/$variant" -G Ninja "${flags[@]}"
  cmake --build "build/$variant" -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "build/$variant" --output-on-failure -j "$jobs"
done
# The Python module (built in the Release tree only) against the command line built beside it,
# with Debian's python3 (PATH may put another python3 first).
/usr/bin/python3 -m pytest -q -p no:cacheprovider python/tests
# `blobtex serve` driven in Debian's Chromium by playwright-core (.tools/, scripts/install-deps.sh).
node tests/browser/explorer_test.mjs build/release/blobtex
