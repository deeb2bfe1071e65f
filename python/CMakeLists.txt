# The Python module `gur` (pybind11; docs/python.md): tasks, the estimator,
# identification, slices, the partition and execution from Python. Built
# when pybind11 and Python's headers are found (GUR_BUILD_PYTHON, ON by
# default; the sanitizer and fuzzing presets turn it off: an ASan-built
# module would need the sanitizer runtime preloaded into the interpreter).
#
# The interpreter: the first python3 on PATH that imports numpy and pytest
# (what the tests need; Debian: python3-numpy, python3-pytest), else
# whatever FindPython3 finds (the tests are then skipped). -DPython3_EXECUTABLE
# chooses another.
if(NOT Python3_EXECUTABLE)
  function(gur_python_has_test_modules result candidate)
    execute_process(COMMAND "${candidate}" -c "import numpy, pytest" RESULT_VARIABLE rc
                    OUTPUT_QUIET ERROR_QUIET)
    if(NOT rc EQUAL 0)
      set(${result} FALSE PARENT_SCOPE)
    endif()
  endfunction()
  find_program(GUR_PYTHON_WITH_TESTS NAMES python3 NAMES_PER_DIR
               VALIDATOR gur_python_has_test_modules)
  if(GUR_PYTHON_WITH_TESTS)
    set(Python3_EXECUTABLE "${GUR_PYTHON_WITH_TESTS}")
  endif()
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python3_FOUND)
  message(STATUS "gur: Python 3's headers not found (python3-dev); the Python module is skipped")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "gur: pybind11 not found (pybind11-dev); the Python module is skipped")
  return()
endif()
if(NOT TARGET gur_report)
  message(STATUS "gur: the Python module needs gur::io and the CLI's report code; skipped")
  return()
endif()

# A shared module links gur's static libraries: they are compiled as
# position-independent code when the module is built. -fno-semantic-interposition
# keeps the calls inside each library as direct (and inlinable) as in the
# position-dependent build, so the executables' code, and the instruction
# counts of benchmarks/callgrind.py, stay what they were.
foreach(lib gur_fast gur_motion gur_io gur_report gur_exact gur_exact_twin gur_sim)
  if(TARGET ${lib})
    set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
      target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
    endif()
  endif()
endforeach()

# NO_EXTRAS: no link-time optimization (it would recompile both TUs at link
# time, serially); the module exports only its init function (hidden
# visibility, and --exclude-libs keeps the static libraries' symbols local).
pybind11_add_module(gur_python MODULE NO_EXTRAS gur_module.cpp gur_module_slices.cpp)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(gur_python PRIVATE "LINKER:--exclude-libs,ALL")
endif()
set_target_properties(gur_python PROPERTIES
  OUTPUT_NAME gur
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(gur_python PRIVATE gur_report gur::io gur::motion gur::fast)
if(TARGET gur_sim)
  target_compile_definitions(gur_python PRIVATE GUR_HAVE_SIM=1)
endif()
target_compile_definitions(gur_python PRIVATE GUR_VERSION="${PROJECT_VERSION}")
gur_target_defaults(gur_python)
# The stub beside the module, for editors and type checkers.
add_custom_command(TARGET gur_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/gur.pyi"
          "${CMAKE_CURRENT_BINARY_DIR}/gur.pyi"
  VERBATIM)

# Installed into the interpreter's site directory, relative to the prefix:
# the first of the interpreter's site directories (site.getsitepackages())
# below CMAKE_INSTALL_PREFIX (Debian's python3 with the default prefix
# /usr/local: lib/python3.11/dist-packages, on its sys.path), else its
# platlib relative to its own prefix (lib/pythonX.Y/site-packages, what
# `pip install --prefix` uses). `cmake --install build --prefix P` then puts
# it under P; PYTHONPATH=P/<dir> finds it there.
execute_process(
  COMMAND "${Python3_EXECUTABLE}" -c [=[
import os, site, sys, sysconfig
prefix = os.path.realpath(sys.argv[1])
for d in site.getsitepackages():
    r = os.path.realpath(d)
    if r.startswith(prefix + os.sep):
        print(os.path.relpath(r, prefix))
        break
else:
    base = sysconfig.get_config_var("platbase") or sys.prefix
    print(os.path.relpath(sysconfig.get_path("platlib"), base))
]=] "${CMAKE_INSTALL_PREFIX}"
  OUTPUT_VARIABLE _gur_site_default OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _gur_site_rc)
if(NOT _gur_site_rc EQUAL 0 OR _gur_site_default STREQUAL "")
  set(_gur_site_default
      "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
endif()
set(GUR_PYTHON_INSTALL_DIR "${_gur_site_default}" CACHE STRING
    "Where the Python module gur is installed, relative to the install prefix")
if(GUR_INSTALL)
  install(TARGETS gur_python LIBRARY DESTINATION "${GUR_PYTHON_INSTALL_DIR}")
  install(FILES gur.pyi DESTINATION "${GUR_PYTHON_INSTALL_DIR}")
endif()

if(GUR_BUILD_TESTS)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy, pytest"
                  RESULT_VARIABLE _gur_py_rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT _gur_py_rc EQUAL 0)
    message(STATUS "gur: ${Python3_EXECUTABLE} lacks numpy or pytest; the Python tests are skipped")
  else()
    if(GUR_INSTALL)
      add_test(NAME "python: cmake --install puts the module where PYTHONPATH finds it"
               COMMAND ${CMAKE_COMMAND} -DGUR_BUILD_DIR=${PROJECT_BINARY_DIR}
                       -DGUR_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/install-scratch
                       -DGUR_PYTHON_INSTALL_DIR=${GUR_PYTHON_INSTALL_DIR}
                       -DGUR_PYTHON=${Python3_EXECUTABLE}
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/installed_import.cmake)
      set_tests_properties("python: cmake --install puts the module where PYTHONPATH finds it"
                           PROPERTIES LABELS "python;install")
    endif()
    # One CTest per test file, so that ctest -j runs them side by side.
    file(GLOB _gur_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
    foreach(t ${_gur_py_tests})
      get_filename_component(name ${t} NAME_WE)
      add_test(NAME "python: ${name}"
               COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${t}"
               WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/tests")
      set_tests_properties("python: ${name}" PROPERTIES
        LABELS python
        ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};GUR_BINARY=$<TARGET_FILE:gur>;GUR_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
    endforeach()
  endif()
endif()
