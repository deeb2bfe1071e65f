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

if(GUR_BUILD_FUZZERS)
  add_executable(fuzz_task_parser fuzz_task_parser.cpp)
  target_link_libraries(fuzz_task_parser PRIVATE gur::io gur::fast)
  gur_target_defaults(fuzz_task_parser)
  if(DEFINED ENV{LIB_FUZZING_ENGINE} AND NOT "$ENV{LIB_FUZZING_ENGINE}" STREQUAL "")
    separate_arguments(_gur_fuzz_engine UNIX_COMMAND "$ENV{LIB_FUZZING_ENGINE}")
    target_link_libraries(fuzz_task_parser PRIVATE ${_gur_fuzz_engine})
  elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    target_compile_options(fuzz_task_parser PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_task_parser PRIVATE -fsanitize=fuzzer)
  else()
    message(FATAL_ERROR "GUR_BUILD_FUZZERS needs clang (libFuzzer) or LIB_FUZZING_ENGINE; "
                        "use the `fuzz` preset")
  endif()
endif()

if(GUR_BUILD_TESTS)
  add_executable(fuzz_task_parser_replay fuzz_task_parser.cpp replay_main.cpp)
  target_link_libraries(fuzz_task_parser_replay PRIVATE gur::io gur::fast)
  gur_target_defaults(fuzz_task_parser_replay)
  add_test(NAME fuzz_task_parser_replay
           COMMAND fuzz_task_parser_replay ${GUR_FUZZ_CORPUS}/task_parser)
  set_tests_properties(fuzz_task_parser_replay PROPERTIES LABELS fuzz)
endif()

# fuzz_eval: the certification oracle over gur eval queries (certified or
# uncertain, never a violation; docs/certification.md). It needs the exact
# reference, which the `fuzz` preset leaves out; the `fuzz-exact` preset
# builds it with clang, ASan, UBSan and libFuzzer:
#   cmake --preset fuzz-exact && cmake --build --preset fuzz-exact --target fuzz_eval
#   build/fuzz-exact/tests/fuzz/fuzz_eval -max_total_time=300 -max_len=8192 \
#       -timeout=60 corpus-dir tests/fuzz/corpus/eval
if(TARGET gur_compare)
  if(GUR_BUILD_FUZZERS)
    add_executable(fuzz_eval fuzz_eval.cpp)
    target_link_libraries(fuzz_eval PRIVATE gur::compare gur::exact gur::io gur::fast)
    gur_target_defaults(fuzz_eval)
    if(DEFINED ENV{LIB_FUZZING_ENGINE} AND NOT "$ENV{LIB_FUZZING_ENGINE}" STREQUAL "")
      separate_arguments(_gur_fuzz_engine UNIX_COMMAND "$ENV{LIB_FUZZING_ENGINE}")
      target_link_libraries(fuzz_eval PRIVATE ${_gur_fuzz_engine})
    elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      target_compile_options(fuzz_eval PRIVATE -fsanitize=fuzzer)
      target_link_options(fuzz_eval PRIVATE -fsanitize=fuzzer)
    endif()
  endif()
  if(GUR_BUILD_TESTS)
    add_executable(fuzz_eval_replay fuzz_eval.cpp replay_main.cpp)
    target_link_libraries(fuzz_eval_replay PRIVATE gur::compare gur::exact gur::io gur::fast)
    gur_target_defaults(fuzz_eval_replay)
    add_test(NAME fuzz_eval_replay COMMAND fuzz_eval_replay ${GUR_FUZZ_CORPUS}/eval)
    set_tests_properties(fuzz_eval_replay PROPERTIES LABELS fuzz)
  endif()
endif()

# fuzz_cli: the gur program's option parser (every command), the gur eval
# query reader and answer, and the CSV observations reader together
# (fuzz_cli.cpp says what must hold). Needs the CLI library (gur_cli):
#   cmake --preset fuzz && cmake --build --preset fuzz --target fuzz_cli
#   build/fuzz/tests/fuzz/fuzz_cli -close_fd_mask=3 -max_total_time=300 -max_len=4096 \
#       corpus-dir tests/fuzz/corpus/cli
if(TARGET gur_cli)
  if(GUR_BUILD_FUZZERS)
    add_executable(fuzz_cli fuzz_cli.cpp)
    target_link_libraries(fuzz_cli PRIVATE gur_cli)
    gur_target_defaults(fuzz_cli)
    if(DEFINED ENV{LIB_FUZZING_ENGINE} AND NOT "$ENV{LIB_FUZZING_ENGINE}" STREQUAL "")
      separate_arguments(_gur_fuzz_engine UNIX_COMMAND "$ENV{LIB_FUZZING_ENGINE}")
      target_link_libraries(fuzz_cli PRIVATE ${_gur_fuzz_engine})
    elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      target_compile_options(fuzz_cli PRIVATE -fsanitize=fuzzer)
      target_link_options(fuzz_cli PRIVATE -fsanitize=fuzzer)
    endif()
  endif()
  if(GUR_BUILD_TESTS)
    add_executable(fuzz_cli_replay fuzz_cli.cpp replay_main.cpp)
    target_link_libraries(fuzz_cli_replay PRIVATE gur_cli)
    gur_target_defaults(fuzz_cli_replay)
    add_test(NAME fuzz_cli_replay COMMAND fuzz_cli_replay ${GUR_FUZZ_CORPUS}/cli)
    set_tests_properties(fuzz_cli_replay PROPERTIES LABELS fuzz)
  endif()
endif()
