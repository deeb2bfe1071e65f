# Script mode: runs a command and checks that it exits 0 and that its
# standard output is byte for byte the content of a file.
#   -DCMD=<|-list>   the command line
#   -DEXPECTED=<f>   the file standard output must equal
#   -DOUT=<f>        where standard output is kept (for the message)
string(REPLACE "|" ";" cmd "${CMD}")
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_FILE "${OUT}" ERROR_VARIABLE err)
if(NOT "${rc}" STREQUAL "0")
  message(FATAL_ERROR "expected exit code 0, got ${rc}\n--- stderr\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}" "${EXPECTED}" RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "${OUT} differs from ${EXPECTED}: regenerate the example with the "
                      "command, or fix the change that moved it")
endif()
