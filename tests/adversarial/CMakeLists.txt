# The adversarial suite of the gur program (adversarial.py; docs/limits.md):
# one CTest test per family of hostile input, each case with the exit code it
# is owed, within its time limit, with no signal and no NaN or infinity
# printed.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_gur_adv_exact "")
if(TARGET gur_compare)
  set(_gur_adv_exact --exact)
endif()
foreach(family options inputs outputs merge scale angles)
  add_test(NAME "adversarial: ${family}"
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/adversarial.py
                   --gur $<TARGET_FILE:gur> --family ${family} ${_gur_adv_exact})
  set_tests_properties("adversarial: ${family}" PROPERTIES LABELS "cli;adversarial" TIMEOUT 600)
endforeach()
