# Fuzz targets (libFuzzer). Added by the top-level CMakeLists when
# GUR_BUILD_FUZZERS or GUR_BUILD_TESTS is ON.
#
#  GUR_BUILD_FUZZERS=ON (clang): `fuzz_task_parser`, linked with
#    -fsanitize=fuzzer, or with $ENV{LIB_FUZZING_ENGINE} when that is set (the
#    OSS-Fuzz way; see build.sh). The `fuzz` preset also instruments every
#    library (CMAKE_CXX_FLAGS=-fsanitize=address,undefined,fuzzer-no-link):
#      cmake --preset fuzz && cmake --build --preset fuzz --target fuzz_task_parser
#      build/fuzz/tests/fuzz/fuzz_task_parser -dict=tests/fuzz/task_parser.dict \
#          -max_total_time=300 -max_len=4096 corpus-dir tests/fuzz/corpus/task_parser
#  GUR_BUILD_TESTS=ON (any compiler): the same source with replay_main.cpp,
#    registered with CTest to replay the seed corpus.
if(NOT TARGET gur_io)
  message(STATUS "gur: gur::io is not built; tests/fuzz skipped")
  return()
endif()

set(GUR_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# gur_add_fuzzer(<name> <libs>...): the libFuzzer target <name> from
# <name>.cpp (GUR_BUILD_FUZZERS) and, with GUR_BUILD_TESTS, <name>_replay,
# which CTest runs over corpus/<corpus> (the part of <name> after "fuzz_").
function(gur_add_fuzzer name)
  string(REGEX REPLACE "^fuzz_" "" corpus ${name})
  if(GUR_BUILD_FUZZERS)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE ${ARGN})
    gur_target_defaults(${name})
    if(DEFINED ENV{LIB_FUZZING_ENGINE} AND NOT "$ENV{LIB_FUZZING_ENGINE}" STREQUAL "")
      separate_arguments(_gur_fuzz_engine UNIX_COMMAND "$ENV{LIB_FUZZING_ENGINE}")
      target_link_libraries(${name} PRIVATE ${_gur_fuzz_engine})
    elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
      target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    else()
      message(FATAL_ERROR "GUR_BUILD_FUZZERS needs clang (libFuzzer) or LIB_FUZZING_ENGINE; "
                          "use the `fuzz` preset")
    endif()
  endif()
  if(GUR_BUILD_TESTS)
    add_executable(${name}_replay ${name}.cpp replay_main.cpp)
    target_link_libraries(${name}_replay PRIVATE ${ARGN})
    gur_target_defaults(${name}_replay)
    add_test(NAME ${name}_replay COMMAND ${name}_replay ${GUR_FUZZ_CORPUS}/${corpus})
    set_tests_properties(${name}_replay PROPERTIES LABELS fuzz)
  endif()
endfunction()

gur_add_fuzzer(fuzz_task_parser gur::io gur::fast)

# fuzz_eval: the certification oracle over gur eval queries (certified or
# uncertain, never a violation; docs/certification.md). It needs the exact
# reference, which the `fuzz` preset leaves out; the `fuzz-exact` preset
# builds it with clang, ASan, UBSan and libFuzzer:
#   cmake --preset fuzz-exact && cmake --build --preset fuzz-exact --target fuzz_eval
#   build/fuzz-exact/tests/fuzz/fuzz_eval -max_total_time=300 -max_len=8192 \
#       -timeout=60 corpus-dir tests/fuzz/corpus/eval
if(TARGET gur_compare)
  gur_add_fuzzer(fuzz_eval gur::compare gur::exact gur::io gur::fast)
endif()

# fuzz_cli: the gur program's option parser (every command), the gur eval
# query reader and answer, and the CSV observations reader together
# (fuzz_cli.cpp says what must hold). Needs the CLI library (gur_cli):
#   cmake --preset fuzz && cmake --build --preset fuzz --target fuzz_cli
#   build/fuzz/tests/fuzz/fuzz_cli -close_fd_mask=3 -max_total_time=300 -max_len=4096 \
#       corpus-dir tests/fuzz/corpus/cli
if(TARGET gur_cli)
  gur_add_fuzzer(fuzz_cli gur_cli)
endif()
