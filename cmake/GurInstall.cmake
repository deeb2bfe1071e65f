# Install rules and the exported package configuration.
#
# A user's project does
#     find_package(gur 0.1 REQUIRED)                      # gur::fast alone
#     find_package(gur 0.1 REQUIRED COMPONENTS io)        # + gur::io (nlohmann_json)
#     find_package(gur 0.1 REQUIRED COMPONENTS exact compare)  # + the CGAL reference
# gur::fast needs nothing but the standard library; each other component
# looks up its own dependencies only when it is asked for.
include(CMakePackageConfigHelpers)

set(GUR_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/gur" CACHE STRING
    "Where gurConfig.cmake is installed, relative to the prefix")

# gur_install_component(<component> <target> <include dir>)
function(gur_install_component component target include_dir)
  install(TARGETS ${target} EXPORT gur_${component}_targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${include_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT gur_${component}_targets
    FILE gur-${component}-targets.cmake
    NAMESPACE gur::
    DESTINATION ${GUR_INSTALL_CMAKEDIR})
endfunction()

gur_install_component(fast gur_fast ${PROJECT_SOURCE_DIR}/float/include)
set(GUR_INSTALLED_COMPONENTS fast)
gur_install_component(motion gur_motion ${PROJECT_SOURCE_DIR}/motion/include)
list(APPEND GUR_INSTALLED_COMPONENTS motion)
if(TARGET gur_io)
  gur_install_component(io gur_io ${PROJECT_SOURCE_DIR}/io/include)
  list(APPEND GUR_INSTALLED_COMPONENTS io)
endif()
if(TARGET gur_exact)
  gur_install_component(exact gur_exact ${PROJECT_SOURCE_DIR}/exact/include)
  list(APPEND GUR_INSTALLED_COMPONENTS exact)
endif()
if(TARGET gur_compare)
  gur_install_component(compare gur_compare ${PROJECT_SOURCE_DIR}/compare/include)
  list(APPEND GUR_INSTALLED_COMPONENTS compare)
endif()

configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/gurConfig.cmake.in
  ${PROJECT_BINARY_DIR}/gurConfig.cmake
  INSTALL_DESTINATION ${GUR_INSTALL_CMAKEDIR})
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/gurConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/gurConfig.cmake
  ${PROJECT_BINARY_DIR}/gurConfigVersion.cmake
  DESTINATION ${GUR_INSTALL_CMAKEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/task-format.md
  DESTINATION ${CMAKE_INSTALL_DOCDIR} OPTIONAL)
