# gur::exact — the reference built on CGAL's exact kernels from the geometric
# definitions of SPEC.md. CGAL's heavy headers stay inside src/*.cpp; the
# public headers in include/gur/exact/ are small and CGAL-free, so that
# compare/, the CLI and the tests compile quickly against them.
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${CGAL_MODULES_DIR})
find_package(MPFI REQUIRED)

file(GLOB GUR_EXACT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM GUR_EXACT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/numeric_twin.cpp)

# The interval twin of the on-line reference (docs/certification.md, "The
# interval twin"): the same sources compiled with GUR_EXACT_TWIN, where the
# rationals are double intervals, into gur::exact::twin. Its objects are part
# of gur_exact.
set(GUR_EXACT_TWIN_SOURCES)
foreach(name angle beta_max carc cedge cface contact_edge contact_vertex estimator libm
             numeric numeric_twin sensing uncertainty)
  list(APPEND GUR_EXACT_TWIN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}.cpp)
endforeach()
add_library(gur_exact_twin OBJECT ${GUR_EXACT_TWIN_SOURCES})
target_include_directories(gur_exact_twin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(gur_exact_twin SYSTEM PRIVATE ${MPFI_INCLUDE_DIR})
target_compile_definitions(gur_exact_twin PRIVATE CGAL_USE_MPFI GUR_EXACT_TWIN)
target_link_libraries(gur_exact_twin PRIVATE gur::fast gur::motion CGAL::CGAL Boost::boost)
gur_target_defaults(gur_exact_twin)

add_library(gur_exact ${GUR_EXACT_SOURCES} $<TARGET_OBJECTS:gur_exact_twin>)
add_library(gur::exact ALIAS gur_exact)
set_target_properties(gur_exact PROPERTIES EXPORT_NAME exact OUTPUT_NAME gur_exact)
target_include_directories(gur_exact PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(gur_exact SYSTEM PRIVATE ${MPFI_INCLUDE_DIR})
target_compile_definitions(gur_exact PRIVATE CGAL_USE_MPFI)
target_link_libraries(gur_exact
  PUBLIC gur::fast gur::motion
  PRIVATE CGAL::CGAL Boost::boost ${MPFI_LIBRARIES})
gur_target_defaults(gur_exact)
