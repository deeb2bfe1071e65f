# Script mode (python/CMakeLists.txt): `cmake --install BUILD --prefix P`
# puts the module and its stub in P/GUR_PYTHON_INSTALL_DIR, where
# PYTHONPATH finds them, and the installed module is the one imported.
file(REMOVE_RECURSE "${GUR_SCRATCH}")
set(prefix "${GUR_SCRATCH}/prefix")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${GUR_BUILD_DIR}" --prefix "${prefix}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}")
endif()
set(site "${prefix}/${GUR_PYTHON_INSTALL_DIR}")
if(NOT EXISTS "${site}/gur.pyi")
  message(FATAL_ERROR "no gur.pyi in ${site}")
endif()
set(ENV{PYTHONPATH} "${site}")
execute_process(
  COMMAND "${GUR_PYTHON}" -c
          "import gur, os, sys; f = os.path.realpath(gur.__file__); assert f.startswith(os.path.realpath(sys.argv[1])), f; print(f, gur.default_task())"
          "${site}"
  WORKING_DIRECTORY "${GUR_SCRATCH}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "importing the installed module failed (${rc}):\n${out}")
endif()
message(STATUS "${out}")
