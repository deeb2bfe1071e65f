# gur::motion — the compliant-motion controller (SPEC §7) and the plan it
# executes. float/'s real-time rules: the standard library and gur::fast
# only, noexcept, no allocation per control cycle.
file(GLOB GUR_MOTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gur_motion ${GUR_MOTION_SOURCES})
add_library(gur::motion ALIAS gur_motion)
set_target_properties(gur_motion PROPERTIES EXPORT_NAME motion OUTPUT_NAME gur_motion)
target_include_directories(gur_motion PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(gur_motion PUBLIC cxx_std_20)
target_link_libraries(gur_motion PUBLIC gur_fast)
gur_target_defaults(gur_motion)
