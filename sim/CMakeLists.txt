# gur::sim — the MuJoCo world of an actual task (docs/execution.md, "The
# world"). MuJoCo's headers are included by src/*.cpp only; the public
# headers in include/gur/sim/ are MuJoCo-free. Built only when MuJoCo is
# found (Debian: libmujoco-dev; its CMake config needs OpenGL found,
# libgl-dev, and libqhull-dev for an include directory it names) and gur::exact
# exists (the convex partition and the exact slice).
find_package(mujoco QUIET)
if(NOT mujoco_FOUND)
  message(STATUS "gur: MuJoCo not found; gur::sim (sim/) and its tests are skipped")
  return()
endif()
if(NOT TARGET gur_exact)
  message(STATUS "gur: gur::sim needs gur::exact (GUR_BUILD_EXACT=ON); sim/ is skipped")
  return()
endif()

file(GLOB GUR_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gur_sim ${GUR_SIM_SOURCES})
add_library(gur::sim ALIAS gur_sim)
set_target_properties(gur_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME gur_sim)
target_include_directories(gur_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(gur_sim
  PUBLIC gur::fast gur::motion
  PRIVATE gur::exact mujoco::mujoco)
gur_target_defaults(gur_sim)
