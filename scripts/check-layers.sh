#!/usr/bin/env bash
# Fails when a library file includes a module above its own. The modules, lowest first
# (docs/architecture.md): a module may include itself and modules of a lower rank only, so
# render, plot and bench (one rank) never include each other.
#   core ← math ← field ← skeleton ← blobtree ← attrib ← scene ← render | plot | bench | mesh | query ← io ← serve
# The unit tests of the modules up to blobtree obey the same rule (they build their trees in
# code, tests/testutil/trees.h); the tests of the modules above may also read scenes and
# examples (io), since their inputs are scenes. The CLI sits above everything.
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A rank=([core]=0 [math]=1 [field]=2 [skeleton]=3 [blobtree]=4 [attrib]=5 [scene]=6
                 [render]=7 [plot]=7 [bench]=7 [mesh]=7 [query]=7 [io]=8 [serve]=9)
bad=0
for dir in include/blobtex/* src/*; do
  module="$(basename "$dir")"
  if [ -z "${rank[$module]+x}" ]; then
    echo "check-layers: $dir: module '$module' has no rank in scripts/check-layers.sh" >&2
    bad=1
    continue
  fi
  tests='_test\.cpp:'  # the files left out
  if [ "${rank[$module]}" -le "${rank[blobtree]}" ]; then tests='^$'; fi
  while IFS= read -r hit; do
    file="${hit%%:*}"
    rest="${hit#*:}"
    line="${rest%%:*}"
    used="$(sed -E 's|.*#include "blobtex/([a-z_]+)/.*|\1|' <<<"$rest")"
    [ "$used" = "$module" ] && continue
    if [ -z "${rank[$used]+x}" ] || [ "${rank[$used]}" -ge "${rank[$module]}" ]; then
      echo "check-layers: $file:$line: $module includes $used, which is not below it" >&2
      bad=1
    fi
  done < <(grep -Hn '#include "blobtex/' "$dir" -r --include='*.h' --include='*.cpp' \
             | grep -v "$tests" || true)
done
exit "$bad"
