# The test suite: Catch2 2.13 executables (one per library), RapidCheck
# properties inside them, CLI tests that run the gur program, and a consumer
# project built against the installed tree. Everything is registered with
# CTest; `ctest --preset <preset>` runs it all.
find_package(Catch2 2.13 REQUIRED)
find_package(rapidcheck REQUIRED)
include(Catch)

# Catch2's main() is compiled once and shared by every suite.
add_library(gur_catch_main OBJECT catch_main.cpp)
target_link_libraries(gur_catch_main PUBLIC Catch2::Catch2)

set(GUR_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(GUR_EXAMPLES_DIR "${PROJECT_SOURCE_DIR}/examples")

# gur_add_suite(<name> <dir> <libs>...): one Catch2 executable from every
# .cpp in <dir>, each TEST_CASE registered with CTest on its own.
function(gur_add_suite name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs} $<TARGET_OBJECTS:gur_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 rapidcheck ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    GUR_TEST_DATA_DIR="${GUR_TEST_DATA_DIR}"
    GUR_EXAMPLES_DIR="${GUR_EXAMPLES_DIR}")
  gur_target_defaults(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES LABELS ${dir})
  add_test(NAME "${name} registers every test case"
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${name}> -DNAME=${name}
                   -DBUILD_DIR=${PROJECT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_discovery.cmake)
  set_tests_properties("${name} registers every test case" PROPERTIES LABELS ${dir})
endfunction()

gur_add_suite(gur_fast_tests float gur::fast)
# docs/estimator.md's usage example is tests/float/test_fast_example.cpp's.
add_test(NAME "docs/estimator.md shows the usage example"
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/float/test_fast_example.cpp
                 -DDOC=${PROJECT_SOURCE_DIR}/docs/estimator.md
                 "-DMARKER=<!-- the example of tests/float/test_fast_example.cpp -->"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_example.cmake)
set_tests_properties("docs/estimator.md shows the usage example" PROPERTIES LABELS float)
gur_add_suite(gur_motion_tests motion gur::motion gur::fast)
# The no-allocation tests count through one replaced global allocator.
foreach(suite gur_fast_tests gur_motion_tests)
  if(TARGET ${suite})
    target_sources(${suite} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/counting_allocator.cpp)
  endif()
endforeach()
if(TARGET gur_io)
  gur_add_suite(gur_io_tests io gur::io gur::fast)
endif()
if(TARGET gur_exact)
  gur_add_suite(gur_exact_tests exact gur::exact gur::fast)
endif()
if(TARGET gur_exact)
  # The interval twin's numbers (exact/src/numeric.hpp under GUR_EXACT_TWIN).
  gur_add_suite(gur_twin_tests twin gur::exact gur::fast CGAL::CGAL)
  target_compile_definitions(gur_twin_tests PRIVATE GUR_EXACT_TWIN CGAL_USE_MPFI)
  target_include_directories(gur_twin_tests PRIVATE ${PROJECT_SOURCE_DIR}/exact/src)
  target_include_directories(gur_twin_tests SYSTEM PRIVATE ${MPFI_INCLUDE_DIR})
  target_link_libraries(gur_twin_tests PRIVATE ${MPFI_LIBRARIES})
endif()
if(TARGET gur_compare)
  gur_add_suite(gur_compare_tests compare gur::compare gur::exact gur::fast)
endif()
if(TARGET gur_sim)
  gur_add_suite(gur_sim_tests sim gur::sim gur::exact gur::fast)
endif()
# docs/equations.md names only what exists: every function, quantity and test
# file of its table (tests/docs/check_equations.py, standard library only).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME "docs: equations.md names only what exists"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_equations.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties("docs: equations.md names only what exists" PROPERTIES LABELS docs)

if(TARGET gur)
  add_subdirectory(cli)
  add_subdirectory(adversarial)
  if(TARGET gur_exact)
    add_subdirectory(slurm)
  endif()
endif()
if(GUR_INSTALL)
  add_subdirectory(install)
endif()

# Short functions: no library function over 120 lines but those
# scripts/long_functions.txt still allows (at most their listed length; it
# lists none today).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME "function lengths: the brace counter counts a known text right"
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py --self-test)
  add_test(NAME "function lengths: no library function over 120 lines outside the allow-list"
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py
                   --max 120 --allow ${PROJECT_SOURCE_DIR}/scripts/long_functions.txt)
  set_tests_properties("function lengths: the brace counter counts a known text right"
                       "function lengths: no library function over 120 lines outside the allow-list"
                       PROPERTIES LABELS lint)
endif()
