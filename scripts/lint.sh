#!/usr/bin/env bash
# clang-tidy (the root .clang-tidy, warnings are errors) over gur's own
# sources in float/, io/, compare/ and cli/, using a build directory's
# compile_commands.json (default build/release). exact/ is left out: its CGAL
# translation units take minutes to analyse and are covered by the sanitizer
# build instead.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build/release}
[[ -f $build/compile_commands.json ]] || { echo "lint: no $build/compile_commands.json; build first" >&2; exit 2; }
mapfile -t files < <(git ls-files -- 'float/src/*.cpp' 'io/src/*.cpp' 'compare/src/*.cpp' 'cli/*.cpp')
log=$(mktemp)
rc=0
printf '%s\n' "${files[@]}" | xargs -P 2 -n 4 clang-tidy -p "$build" --quiet >"$log" 2>&1 || rc=$?
grep -vE '^[0-9]+ warnings? generated|^Suppressed|^Use -header-filter' "$log" || true
rm -f "$log"
if ((rc != 0)); then
  echo "lint: clang-tidy found problems (see above)" >&2
  exit 1
fi
echo "lint: ${#files[@]} files pass clang-tidy"
