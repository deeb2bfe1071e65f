#!/usr/bin/env bash
# The whole test suite: the README's second quick-start command, and what CI
# runs (.ci/run). Stages, each timed:
#   release     configure + build the `release` preset, run CTest
#               (the Python module's pytest suite included, label python)
#   tidy        clang-tidy over gur's own sources (scripts/lint.sh), using
#               the release build's compile_commands.json; not in the default
#               set (it takes ~10 minutes on two cores): --only release,tidy
#   asan-ubsan  the same under AddressSanitizer + UndefinedBehaviorSanitizer
#               (without the Python module: docs/python.md)
#   float-only  GUR_BUILD_EXACT=OFF: float/ and its tests with CGAL, Boost,
#               GMP and MPFR headers made unreachable, then a check that no
#               object depends on any of their headers
#   fuzz        clang + libFuzzer: the task parser fuzzer and the CLI fuzzer
#               (options, eval queries, CSV), each for a bounded time
#
# Usage: scripts/test.sh [--werror] [--only STAGE[,STAGE...]] [--fuzz-seconds N]
# Environment: GUR_WERROR=ON is the same as --werror.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

werror="${GUR_WERROR:-OFF}"
stages="release,asan-ubsan,float-only,fuzz"
fuzz_seconds=60
while (($#)); do
  case "$1" in
    --werror) werror=ON ;;
    --only) stages="$2"; shift ;;
    --fuzz-seconds) fuzz_seconds="$2"; shift ;;
    -h|--help) awk 'NR > 1 && /^#/ { print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    *) echo "test.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

want() { [[ ",$stages," == *",$1,"* ]]; }
stamp() { date +%s; }
t_all=$(stamp)
summary=()
finish() {
  local name=$1 t0=$2
  summary+=("$(printf '%-11s %5ss' "$name" $(( $(stamp) - t0 )))")
}

build_and_test() {
  local preset=$1
  local t0; t0=$(stamp)
  echo "==> [$preset] configure"
  cmake --preset "$preset" -DGUR_WERROR="$werror" >/dev/null
  echo "==> [$preset] build"
  cmake --build --preset "$preset"
  echo "==> [$preset] test"
  ctest --preset "$preset"
  finish "$preset" "$t0"
}

if want release; then build_and_test release; fi
if want tidy; then
  t0=$(stamp)
  echo "==> [tidy] clang-tidy"
  bash scripts/lint.sh build/release
  finish tidy "$t0"
fi
if want asan-ubsan; then build_and_test asan-ubsan; fi

if want float-only; then
  t0=$(stamp)
  echo "==> [float-only] configure, build and test with the exact stack's headers hidden"
  hide=(/usr/include/CGAL /usr/include/boost)
  inner="cmake --preset float-only -DGUR_WERROR=$werror >/dev/null && cmake --build --preset float-only && ctest --preset float-only"
  if [[ $(id -u) -eq 0 ]] && unshare -m true 2>/dev/null; then
    empty=$(mktemp -d)
    mounts=""
    for d in "${hide[@]}"; do [[ -d $d ]] && mounts+="mount --bind $empty $d && "; done
    for f in /usr/include/gmp.h /usr/include/x86_64-linux-gnu/gmp.h /usr/include/mpfr.h /usr/include/mpfi.h; do
      [[ -f $f ]] && mounts+="mount --bind /dev/null $f && "
    done
    unshare -m sh -c "${mounts} ${inner}"
    rmdir "$empty"
  else
    echo "    (not root or no mount namespaces: building normally; the dependency check below still applies)"
    sh -c "$inner"
  fi
  echo "==> [float-only] no object depends on a CGAL, Boost, GMP or MPFR header"
  if ninja -C build/float-only -t deps | grep -E '/(CGAL|boost)/|gmp|mpfr|mpfi' >/dev/null; then
    ninja -C build/float-only -t deps | grep -E '/(CGAL|boost)/|gmp|mpfr|mpfi' | head
    echo "float-only: an object depends on an exact-stack header" >&2
    exit 1
  fi
  finish float-only "$t0"
fi

if want fuzz; then
  t0=$(stamp)
  echo "==> [fuzz] build the libFuzzer targets (clang)"
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz
  corpus_work=build/fuzz/corpus/task_parser
  mkdir -p "$corpus_work"
  echo "==> [fuzz] fuzz_task_parser for ${fuzz_seconds}s"
  build/fuzz/tests/fuzz/fuzz_task_parser "$corpus_work" tests/fuzz/corpus/task_parser \
    -dict=tests/fuzz/task_parser.dict -max_total_time="$fuzz_seconds" -max_len=4096 \
    -print_final_stats=1 -artifact_prefix=build/fuzz/ 2>&1 | tail -n 20
  corpus_work=build/fuzz/corpus/cli
  mkdir -p "$corpus_work"
  echo "==> [fuzz] fuzz_cli (the option parser, the eval reader, the CSV reader) for ${fuzz_seconds}s"
  build/fuzz/tests/fuzz/fuzz_cli "$corpus_work" tests/fuzz/corpus/cli -close_fd_mask=3 \
    -max_total_time="$fuzz_seconds" -max_len=4096 -print_final_stats=1 \
    -artifact_prefix=build/fuzz/ 2>&1 | tail -n 20
  finish fuzz "$t0"
fi

echo
echo "test.sh: all stages passed"
printf '  %s\n' "${summary[@]}"
printf '  %-11s %5ss\n' total $(( $(stamp) - t_all ))
