# Script mode: runs a command, expects exit 0, then checks that a file it
# should have written exists and holds a string.
#   -DCMD=<|-list>  the command line
#   -DFILE=<path>   the file (removed first)
#   -DHOLDS=<re>    regex its content must match
string(REPLACE "|" ";" cmd "${CMD}")
file(REMOVE "${FILE}")
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "exit ${rc}\n--- stdout\n${out}\n--- stderr\n${err}")
if(NOT "${rc}" STREQUAL "0")
  message(FATAL_ERROR "expected exit code 0, got ${rc}")
endif()
if(NOT EXISTS "${FILE}")
  message(FATAL_ERROR "${FILE} was not written")
endif()
file(READ "${FILE}" content)
if(NOT content MATCHES "${HOLDS}")
  message(FATAL_ERROR "${FILE} does not match ${HOLDS}")
endif()
