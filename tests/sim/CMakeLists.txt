# `culture sim` end to end: a trial, a small study, its report, refusals.
add_test(NAME sim/cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli.sh $<TARGET_FILE:culture>
  ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
