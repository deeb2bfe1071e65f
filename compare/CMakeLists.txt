# gur::compare — cross-checks gur::fast against gur::exact: generators of
# random, near-degenerate and physical cases, and the certification of each
# float result.
file(GLOB GUR_COMPARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT GUR_COMPARE_SOURCES)
  message(STATUS "gur: compare/src has no sources yet; gur::compare skipped")
  return()
endif()
add_library(gur_compare ${GUR_COMPARE_SOURCES})
add_library(gur::compare ALIAS gur_compare)
set_target_properties(gur_compare PROPERTIES EXPORT_NAME compare OUTPUT_NAME gur_compare)
target_include_directories(gur_compare PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gur_compare PUBLIC gur::fast gur::exact)
gur_target_defaults(gur_compare)
