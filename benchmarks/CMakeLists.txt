# Google Benchmark programs: every benchmarks/bench_*.cpp is one executable
# (built with the same -ffp-contract=off as the library it times).
find_package(benchmark 1.7 REQUIRED)
file(GLOB GUR_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${GUR_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gur::fast benchmark::benchmark)
  if(name STREQUAL "bench_sim")
    # MuJoCo's step time (sim/): only where gur::sim is built.
    if(TARGET gur_sim)
      target_link_libraries(${name} PRIVATE gur::sim)
    else()
      set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL TRUE)
    endif()
  elseif(name MATCHES "exact|compare|slice" )
    if(TARGET gur_compare)
      target_link_libraries(${name} PRIVATE gur::compare gur::exact)
    else()
      set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL TRUE)
    endif()
  endif()
  if(name MATCHES "control")
    target_link_libraries(${name} PRIVATE gur::motion)
  endif()
  gur_target_defaults(${name})
endforeach()

# The fixed workload that benchmarks/callgrind.py counts instructions of
# (no Google Benchmark: a plain loop over a fixed number of calls).
add_executable(callgrind_driver ${CMAKE_CURRENT_SOURCE_DIR}/callgrind_driver.cpp)
target_link_libraries(callgrind_driver PRIVATE gur::fast)
gur_target_defaults(callgrind_driver)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _gur_bt)
target_compile_definitions(callgrind_driver PRIVATE
  GUR_CG_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_gur_bt}} -ffp-contract=off"
  GUR_CG_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# The instruction-count check (benchmarks/callgrind.py against
# benchmarks/baseline/callgrind.json), label `perf`. It is registered only
# for Release builds with valgrind and Python 3 present, and skips itself
# (exit 77) where the CPU, glibc, compiler or flags differ from the
# baseline's, since the counts are then not comparable.
find_program(GUR_VALGRIND valgrind)
find_package(Python3 COMPONENTS Interpreter QUIET)
if(GUR_BUILD_TESTS AND GUR_VALGRIND AND Python3_Interpreter_FOUND AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME perf_callgrind
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/callgrind.py
            --driver $<TARGET_FILE:callgrind_driver> --ctest)
  set_tests_properties(perf_callgrind PROPERTIES LABELS perf SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# gur against Orocos BFL's filters (built only where BFL is found).
add_subdirectory(peers)
