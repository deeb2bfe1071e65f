#!/bin/bash -eu
# Builds the task-parser fuzzer the OSS-Fuzz way: with the compiler, flags and
# fuzzing engine the environment provides, into $OUT, plus its dictionary and
# seed corpus (fuzz_task_parser.dict, fuzz_task_parser_seed_corpus.zip).
#
#   CXX                 compiler (OSS-Fuzz: clang++)
#   CXXFLAGS            sanitizer and coverage flags (OSS-Fuzz sets them,
#                       e.g. -fsanitize=address -fsanitize-address-use-after-scope
#                       -fsanitize=fuzzer-no-link)
#   LIB_FUZZING_ENGINE  the engine to link (OSS-Fuzz: -fsanitize=fuzzer, or
#                       an AFL/honggfuzz driver library)
#   OUT                 output directory
#
# Outside OSS-Fuzz the defaults build a libFuzzer binary with ASan:
#   tests/fuzz/build.sh && build/oss-fuzz/fuzz_task_parser -max_total_time=60
# Only gur's own sources are compiled (float/src and io/src: standard library
# and nlohmann/json, which is header-only).
SRC_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
CXX=${CXX:-clang++}
CXXFLAGS=${CXXFLAGS:--fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer -g -O1}
LIB_FUZZING_ENGINE=${LIB_FUZZING_ENGINE:--fsanitize=fuzzer}
OUT=${OUT:-$SRC_ROOT/build/oss-fuzz}
WORK_DIR=${WORK:-$OUT}/fuzz_task_parser.obj

mkdir -p "$OUT" "$WORK_DIR"
# -ffp-contract=off as in every gur build (bit-for-bit arithmetic).
flags=(-std=c++20 -ffp-contract=off -I"$SRC_ROOT/float/include" -I"$SRC_ROOT/io/include")
objects=()
for src in "$SRC_ROOT"/float/src/*.cpp "$SRC_ROOT"/io/src/*.cpp; do
  obj="$WORK_DIR/$(basename "$(dirname "$(dirname "$src")")")_$(basename "$src" .cpp).o"
  # shellcheck disable=SC2086  # CXXFLAGS is a list of flags
  $CXX $CXXFLAGS "${flags[@]}" -c "$src" -o "$obj"
  objects+=("$obj")
done
# shellcheck disable=SC2086
$CXX $CXXFLAGS "${flags[@]}" "$SRC_ROOT/tests/fuzz/fuzz_task_parser.cpp" "${objects[@]}" \
  $LIB_FUZZING_ENGINE -o "$OUT/fuzz_task_parser"

cp "$SRC_ROOT/tests/fuzz/task_parser.dict" "$OUT/fuzz_task_parser.dict"
if command -v zip >/dev/null; then
  rm -f "$OUT/fuzz_task_parser_seed_corpus.zip"
  (cd "$SRC_ROOT/tests/fuzz/corpus/task_parser" && zip -q -r "$OUT/fuzz_task_parser_seed_corpus.zip" .)
else
  echo "build.sh: zip not found; seed corpus not packaged (it is tests/fuzz/corpus/task_parser)" >&2
fi
echo "build.sh: built $OUT/fuzz_task_parser"
