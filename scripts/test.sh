#!/usr/bin/env bash
# Builds blobtex twice (Release with warnings as errors; Debug with AddressSanitizer and
# UndefinedBehaviorSanitizer) and runs the whole test suite in both, after checking that no
# library file includes a module above its own (scripts/check-layers.sh); then the Python
# module's tests (pytest) and the live explorer's browser test (headless Chromium).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc 2>/dev/null || echo 2)"

# One build's suite. A failing test's output is printed again at the very end, so that the tail
# of the log (often all a CI report keeps) says why it failed. One failure is forgiven, and
# only one kind: LeakSanitizer's own runtime crashing at exit ("Tracer caught signal 11 ...
# LeakSanitizer has encountered a fatal error") after the test has passed. That is a known
# defect of the sanitizer runtime's stop-the-world tracer (reported by many projects; seen here
# twice, each time in a Mesher test after it passed), not a leak report and not our code: those
# tests are run again, and only a second failure fails the suite. Anything else fails at once.
run_ctest() {
  local variant="$1" log="build/$1/ctest.log"
  local -x ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  local -x UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  if ctest --test-dir "build/$variant" --output-on-failure -j "$jobs" 2>&1 | tee "$log"; then
    return 0
  fi
  local failed crashes
  failed="$(wc -l < "build/$variant/Testing/Temporary/LastTestsFailed.log")"
  crashes="$(grep -c 'LeakSanitizer has encountered a fatal error' "$log" || true)"
  echo "== $variant: $failed test(s) failed; LeakSanitizer runtime crashes among them: $crashes"
  if [ "$variant" = sanitize ] && [ "$crashes" -ge "$failed" ]; then
    echo "== $variant: every failure is the sanitizer runtime's exit-time crash: running them again"
    ctest --test-dir "build/$variant" --rerun-failed --output-on-failure && return 0
  else
    echo "== $variant: the failed tests again, for their output"
    ctest --test-dir "build/$variant" --rerun-failed --output-on-failure || true
  fi
  return 1
}
bash scripts/check-layers.sh
for variant in release sanitize; do
  if [ "$variant" = release ]; then
    flags=(-DCMAKE_BUILD_TYPE=Release -DBLOBTEX_WERROR=ON)
  else
    flags=(-DCMAKE_BUILD_TYPE=Debug -DBLOBTEX_WERROR=ON -DBLOBTEX_SANITIZE=ON)
  fi
  cmake -S . -B "build/$variant" -G Ninja "${flags[@]}"
  cmake --build "build/$variant" -j "$jobs"
  run_ctest "$variant"
done
# The Python module (built in the Release tree only) against the command line built beside it,
# with Debian's python3 (PATH may put another python3 first).
/usr/bin/python3 -m pytest -q -p no:cacheprovider python/tests
# `blobtex serve` driven in Debian's Chromium by playwright-core (.tools/, scripts/install-deps.sh).
node tests/browser/explorer_test.mjs build/release/blobtex
