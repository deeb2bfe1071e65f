# gur::fast — the real-time path in double precision. Standard library only:
# no CGAL, GMP, MPFR or Boost may be reachable from here (GUR_BUILD_EXACT=OFF
# builds this directory and its tests on a machine without them).
#
# Sources are globbed (CONFIGURE_DEPENDS re-checks the list at build time):
# every file in src/ belongs to the library, and nothing else does.
file(GLOB GUR_FAST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gur_fast ${GUR_FAST_SOURCES})
add_library(gur::fast ALIAS gur_fast)
set_target_properties(gur_fast PROPERTIES EXPORT_NAME fast OUTPUT_NAME gur_fast)
target_include_directories(gur_fast PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(gur_fast PUBLIC cxx_std_20)
gur_target_defaults(gur_fast)
