# The driver's contract on hostile command lines and file systems: exit codes, refusals, and
# that no command reports success for output it did not write.
add_test(NAME cli_robustness
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/robustness.sh $<TARGET_FILE:culture>
          ${CMAKE_SOURCE_DIR}/examples)
# Property: 200 random cultures that build play the same from the .cbin as from source
# (about 600 processes: labelled slow, so the sanitizer pass of CI skips it).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli_cbin_property
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cbin_property.py
          $<TARGET_FILE:culture> --count 200)
set_tests_properties(cli_cbin_property PROPERTIES LABELS slow)
# The one error contract: the exact exit status of each kind of error, in study, sim and the
# store commands (runtime/base/include/culture/base/error.h).
# The whole table runs a few boat trials and small studies: about 12 s in Release, slow under
# ASan, so labelled slow; its strict-option and limit cases (the inputs that overflowed or
# saturated before) run on their own under the sanitizers too.
add_test(NAME cli_exit_codes
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_codes.sh $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli_exit_codes PROPERTIES LABELS slow)
add_test(NAME cli_exit_codes_strict
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/exit_codes.sh $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR}
          strict)
# Thread creation refused by the system: an error, never a hang or an abort (not under the
# sanitizers: their shadow memory does not fit the address-space limit).
if(NOT CULTURE_SANITIZE AND NOT CULTURE_TSAN)
  add_test(NAME cli_thread_limits
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/threads.sh $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR})
endif()
# `culture test`: the examples' expectations hold, and a broken rule fails them with its reason.
add_test(NAME cli_expectations
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expectations.sh $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR})
# `culture serve`: a scripted JSON-lines exchange against the one-shot commands, then hostile
# lines (not JSON, wrong types, over the bounds, random bytes), each answered by an error.
add_test(NAME cli_serve
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/serve.py $<TARGET_FILE:culture>
          ${CMAKE_SOURCE_DIR}/examples)
# `culture completion bash` driven as bash drives it, and `culture completion man`.
add_test(NAME cli_completion
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion.sh $<TARGET_FILE:culture>
          ${CMAKE_CURRENT_BINARY_DIR}/completion-work)
