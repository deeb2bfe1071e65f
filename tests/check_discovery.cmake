# Script mode: every TEST_CASE of a Catch2 suite must be its own CTest entry.
# catch_discover_tests splits the listed names as a CMake list, so a name
# with an unbalanced '[' or ']' silently merges the tests after it into one
# entry that runs none of them, and a ';' splits a name into two entries
# that match no test. -DEXE=<suite binary> -DNAME=<suite name>
# -DBUILD_DIR=<build tree>.
execute_process(COMMAND "${EXE}" --list-test-names-only OUTPUT_VARIABLE listed RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 AND NOT rc GREATER 0)
  message(FATAL_ERROR "${EXE} --list-test-names-only failed: ${rc}")
endif()
# Count lines, not list elements: a CMake list of the names would merge at
# the same brackets that merge catch_discover_tests' entries.
string(REGEX MATCHALL "\n" newlines "${listed}")
list(LENGTH newlines n_listed)
execute_process(COMMAND "${CMAKE_CTEST_COMMAND}" --test-dir "${BUILD_DIR}" -N -R "^${NAME}:"
                OUTPUT_VARIABLE registered)
string(REGEX MATCHALL "Test +#[0-9]+:" entries "${registered}")
list(LENGTH entries n_registered)
message(STATUS "${NAME}: ${n_listed} test cases, ${n_registered} CTest entries")
if(NOT n_listed EQUAL n_registered)
  string(REPLACE "[" "<lb>" shown "${listed}")
  string(REPLACE "]" "<rb>" shown "${shown}")
  string(REPLACE ";" "<sc>" shown "${shown}")
  string(REGEX MATCHALL "[^\n]*<(lb|rb|sc)>[^\n]*" suspicious "${shown}")
  foreach(name IN LISTS suspicious)
    message(STATUS "  suspicious name (<lb> = '[', <rb> = ']', <sc> = ';'): ${name}")
  endforeach()
  message(FATAL_ERROR "${NAME}: ${n_listed} test cases but ${n_registered} CTest entries")
endif()
