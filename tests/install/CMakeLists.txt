# Installs this build into a scratch prefix and builds a consumer project
# against it with find_package(gur), linking gur::fast alone.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DGUR_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DGUR_CONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DGUR_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch
    -DGUR_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DGUR_CXX_FLAGS=${CMAKE_CXX_FLAGS}
    -DGUR_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}
    -DGUR_GENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS install RUN_SERIAL TRUE)
