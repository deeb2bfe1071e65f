# The gur command-line program.
find_package(CLI11 2.1 REQUIRED)

# The built-in default task is examples/peg-in-hole.json, embedded verbatim
# so that `gur describe` with no file shows exactly what the file holds.
set(GUR_DEFAULT_TASK_JSON "${PROJECT_SOURCE_DIR}/examples/peg-in-hole.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${GUR_DEFAULT_TASK_JSON}")
file(READ "${GUR_DEFAULT_TASK_JSON}" GUR_DEFAULT_TASK_TEXT)
configure_file(default_task_json.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/default_task_json.cpp" @ONLY)

# The built-in task's plan (gur execute with no --plan) is
# examples/peg-in-hole.plan.json, embedded the same way.
set(GUR_DEFAULT_PLAN_JSON "${PROJECT_SOURCE_DIR}/examples/peg-in-hole.plan.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${GUR_DEFAULT_PLAN_JSON}")
file(READ "${GUR_DEFAULT_PLAN_JSON}" GUR_DEFAULT_PLAN_TEXT)
configure_file(default_plan_json.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/default_plan_json.cpp" @ONLY)

# gur_report: what the commands write that the Python module (python/)
# writes too — the JSON of validate, describe and execute, the float slice's
# view, JSON and SVG, the float partition's JSON, the embedded default task
# and plan — so that both produce it from the same code. No CLI11, no
# exact reference (slice_view_exact.cpp is gur_cli's).
set(GUR_REPORT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/task_report.cpp
                       ${CMAKE_CURRENT_SOURCE_DIR}/cores.cpp
                       ${CMAKE_CURRENT_SOURCE_DIR}/slice_view.cpp
                       ${CMAKE_CURRENT_SOURCE_DIR}/slice_svg.cpp)
if(TARGET gur_sim)
  list(APPEND GUR_REPORT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/execute_run.cpp)
endif()
add_library(gur_report STATIC ${GUR_REPORT_SOURCES}
                              "${CMAKE_CURRENT_BINARY_DIR}/default_task_json.cpp"
                              "${CMAKE_CURRENT_BINARY_DIR}/default_plan_json.cpp")
target_include_directories(gur_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gur_report PUBLIC gur::io gur::motion gur::fast)
if(TARGET gur_sim)
  target_link_libraries(gur_report PUBLIC gur::sim)
endif()
gur_target_defaults(gur_report)

file(GLOB GUR_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM GUR_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${GUR_REPORT_SOURCES}
     ${CMAKE_CURRENT_SOURCE_DIR}/execute_run.cpp)
# gur execute needs the MuJoCo world; the exact slice's view, the exact reference.
if(NOT TARGET gur_sim)
  list(REMOVE_ITEM GUR_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cmd_execute.cpp)
endif()
if(NOT TARGET gur_compare)
  list(REMOVE_ITEM GUR_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/slice_view_exact.cpp)
endif()
# Every command as a library (the program is cli/app.cpp's run_program), so
# that the CLI fuzzer (tests/fuzz/fuzz_cli.cpp) drives the same parser.
add_library(gur_cli STATIC ${GUR_CLI_SOURCES})
target_include_directories(gur_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gur_cli PUBLIC gur_report gur::io gur::motion gur::fast CLI11::CLI11)
if(TARGET gur_compare)
  target_link_libraries(gur_cli PUBLIC gur::compare gur::exact)
  target_compile_definitions(gur_cli PUBLIC GUR_HAVE_EXACT=1)
endif()
if(TARGET gur_sim)
  target_link_libraries(gur_cli PUBLIC gur::sim)
  target_compile_definitions(gur_cli PUBLIC GUR_HAVE_SIM=1)
endif()
gur_target_defaults(gur_cli)
add_executable(gur main.cpp)
target_link_libraries(gur PRIVATE gur_cli)
# The program sits at the top of the build tree: build/<preset>/gur.
set_target_properties(gur PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
gur_target_defaults(gur)
if(GUR_INSTALL)
  install(TARGETS gur RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
