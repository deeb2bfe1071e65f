# gur::exact — the reference built on CGAL's exact kernels from the geometric
# definitions of SPEC.md. CGAL's heavy headers stay inside src/*.cpp; the
# public headers in include/gur/exact/ are small and CGAL-free, so that
# compare/, the CLI and the tests compile quickly against them.
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${CGAL_MODULES_DIR})
find_package(MPFI REQUIRED)

file(GLOB GUR_EXACT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gur_exact ${GUR_EXACT_SOURCES})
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
