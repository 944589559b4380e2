# The driver's contract on hostile command lines and file systems: exit codes, refusals, and
# that no command reports success for output it did not write.
add_test(NAME cli_robustness
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/robustness.sh $<TARGET_FILE:culture>
          ${CMAKE_SOURCE_DIR}/examples)
