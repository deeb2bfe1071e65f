# gur against Orocos BFL's Kalman and particle filters (docs/peers.md).
# Built only where BFL is found. Its pkg-config file (orocos-bfl.pc, 0.8)
# is broken (it ends with a bare `-I`), so it is found by path: Debian's
# liborocos-bfl-dev puts the headers under <include>/bfl and the library
# as liborocos-bfl. BFL's matrices are Boost uBLAS (header-only).
find_path(GUR_BFL_INCLUDE_DIR filter/extendedkalmanfilter.h PATH_SUFFIXES bfl)
find_library(GUR_BFL_LIBRARY orocos-bfl)
find_package(Boost QUIET)
if(NOT GUR_BFL_INCLUDE_DIR OR NOT GUR_BFL_LIBRARY OR NOT Boost_FOUND)
  message(STATUS "gur: Orocos BFL (or Boost) not found; benchmarks/peers is skipped")
  return()
endif()
message(STATUS "gur: Orocos BFL: ${GUR_BFL_LIBRARY}")

# The one translation unit with BFL's headers (SYSTEM: their warnings are
# not ours).
add_library(gur_peers STATIC leuven.cpp)
target_include_directories(gur_peers SYSTEM PRIVATE ${GUR_BFL_INCLUDE_DIR} ${Boost_INCLUDE_DIRS})
target_link_libraries(gur_peers PUBLIC gur::fast PRIVATE ${GUR_BFL_LIBRARY})
gur_target_defaults(gur_peers)

add_executable(peers_report peers_report.cpp)
target_link_libraries(peers_report PRIVATE gur_peers)
gur_target_defaults(peers_report)

add_executable(bench_peers bench_peers.cpp)
target_link_libraries(bench_peers PRIVATE gur_peers benchmark::benchmark)
gur_target_defaults(bench_peers)

if(GUR_BUILD_TESTS)
  # A few streams: gur's regions always contain the actual geometry, no
  # reading is rejected, the Kalman filters' C-face error decreases.
  add_test(NAME peers_report_check COMMAND peers_report --streams 24 --check)
  set_tests_properties(peers_report_check PROPERTIES LABELS peers TIMEOUT 300)
endif()
