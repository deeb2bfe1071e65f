# Script mode: install, configure the consumer against the install, build it
# and run it. Any failure is fatal, so CTest reports the test as failed.
file(REMOVE_RECURSE "${GUR_SCRATCH}")
set(prefix "${GUR_SCRATCH}/prefix")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}")
  endif()
  message(STATUS "${out}")
endfunction()

run(${CMAKE_COMMAND} --install "${GUR_BUILD_DIR}" --prefix "${prefix}")
if(NOT EXISTS "${prefix}/lib/cmake/gur/gurConfig.cmake" AND NOT EXISTS "${prefix}/lib64/cmake/gur/gurConfig.cmake")
  file(GLOB_RECURSE found "${prefix}/*gurConfig.cmake")
  if(NOT found)
    message(FATAL_ERROR "no gurConfig.cmake installed under ${prefix}")
  endif()
endif()
run(${CMAKE_COMMAND} -S "${GUR_CONSUMER_SOURCE}" -B "${GUR_SCRATCH}/build" -G "${GUR_GENERATOR}"
    "-DCMAKE_PREFIX_PATH=${prefix}"
    "-DCMAKE_CXX_COMPILER=${GUR_CXX_COMPILER}"
    "-DCMAKE_CXX_FLAGS=${GUR_CXX_FLAGS}"
    "-DCMAKE_EXE_LINKER_FLAGS=${GUR_EXE_LINKER_FLAGS}"
    -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${GUR_SCRATCH}/build")
run("${GUR_SCRATCH}/build/consumer")
