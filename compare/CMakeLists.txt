# gur::compare — cross-checks gur::fast against gur::exact: generators of
# random, near-degenerate and physical cases, the certification of each
# float result, and the campaign behind `gur certify` (docs/certification.md).
# gur::io (PRIVATE) reads and writes its JSON: reports and gur eval queries.
# GMP and MPFR (already needed by gur::exact): exact rational comparisons
# where floating point cannot decide (check.cpp), certified sine and cosine
# for the tightened references (rotation.cpp).
find_library(GUR_GMP_LIBRARY gmp REQUIRED)
find_path(GUR_GMP_INCLUDE_DIR gmp.h REQUIRED)
find_library(GUR_MPFR_LIBRARY mpfr REQUIRED)
find_path(GUR_MPFR_INCLUDE_DIR mpfr.h REQUIRED)

if(NOT TARGET gur_io)
  message(STATUS "gur: gur::io (nlohmann_json) is not built; gur::compare skipped")
  return()
endif()

file(GLOB GUR_COMPARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gur_compare ${GUR_COMPARE_SOURCES})
add_library(gur::compare ALIAS gur_compare)
set_target_properties(gur_compare PROPERTIES EXPORT_NAME compare OUTPUT_NAME gur_compare)
target_include_directories(gur_compare PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(gur_compare SYSTEM PRIVATE ${GUR_GMP_INCLUDE_DIR} ${GUR_MPFR_INCLUDE_DIR})
target_link_libraries(gur_compare
  PUBLIC gur::fast gur::exact
  PRIVATE gur::io ${GUR_MPFR_LIBRARY} ${GUR_GMP_LIBRARY})
gur_target_defaults(gur_compare)

# The cross-check once more against the interval twin (exact/CMakeLists.txt).
add_library(gur_compare_twin OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/src/crosscheck.cpp)
target_include_directories(gur_compare_twin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(gur_compare_twin SYSTEM PRIVATE ${GUR_GMP_INCLUDE_DIR} ${GUR_MPFR_INCLUDE_DIR})
target_compile_definitions(gur_compare_twin PRIVATE GUR_EXACT_TWIN)
target_link_libraries(gur_compare_twin PRIVATE gur::fast gur::exact gur::io)
gur_target_defaults(gur_compare_twin)
target_sources(gur_compare PRIVATE $<TARGET_OBJECTS:gur_compare_twin>)
