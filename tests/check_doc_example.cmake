# Script mode: the code between the two `// [usage]` lines of SOURCE is, word
# for word, the ```cpp block that follows the line MARKER in DOC. So the
# document's example is the one the test suite compiles and runs.
# -DSOURCE=<test file> -DDOC=<markdown file> -DMARKER=<line before the block>

# The text of `text` from the end of `open` to the next `close`.
function(between text open close file out)
  string(FIND "${text}" "${open}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${file}: no '${open}'")
  endif()
  string(LENGTH "${open}" n)
  math(EXPR start "${at} + ${n}")
  string(SUBSTRING "${text}" ${start} -1 rest)
  string(FIND "${rest}" "${close}" end)
  if(end EQUAL -1)
    message(FATAL_ERROR "${file}: no '${close}' after '${open}'")
  endif()
  string(SUBSTRING "${rest}" 0 ${end} found)
  set(${out} "${found}" PARENT_SCOPE)
endfunction()

file(READ "${SOURCE}" source)
file(READ "${DOC}" doc)
between("${source}" "// [usage]\n" "// [usage]\n" "${SOURCE}" example)
between("${doc}" "${MARKER}\n\n```cpp\n" "```\n" "${DOC}" block)
if(NOT block STREQUAL example)
  message(FATAL_ERROR "${DOC}'s example differs from ${SOURCE}'s:\n--- doc\n${block}--- test\n${example}")
endif()
message(STATUS "${DOC}'s example is ${SOURCE}'s")
