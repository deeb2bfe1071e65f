# gur::io — the task file format (gur-task/1) and the plan file format
# (gur-plan/1, into gur::motion::Plan), JSON via nlohmann/json: parsing
# with path-named diagnostics, and serialization. Kept apart from gur::fast so
# that a controller linking gur::fast needs nothing but the standard library.
file(GLOB GUR_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT GUR_IO_SOURCES)
  message(STATUS "gur: io/src has no sources yet; gur::io skipped")
  return()
endif()
add_library(gur_io ${GUR_IO_SOURCES})
add_library(gur::io ALIAS gur_io)
set_target_properties(gur_io PROPERTIES EXPORT_NAME io OUTPUT_NAME gur_io)
target_include_directories(gur_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gur_io PUBLIC gur::fast gur::motion nlohmann_json::nlohmann_json)
gur_target_defaults(gur_io)
