# `culture sim` end to end: a trial, a small study, its report, refusals.
add_test(NAME sim/cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli.sh $<TARGET_FILE:culture>
  ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
# kill -9 at random moments, --resume: the store equals an uninterrupted run's (a few seconds).
add_test(NAME sim/resume COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh $<TARGET_FILE:culture>
  ${CMAKE_SOURCE_DIR})
