# `culture sim` end to end: a trial, a small study, its report, refusals.
add_test(NAME sim/cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli.sh $<TARGET_FILE:culture>
  ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
# kill -9 at random moments, --resume: the store equals an uninterrupted run's. About 5 s of CPU
# in a Release build but over 5 minutes under ASan, hence slow (the Release stage of CI runs it).
add_test(NAME sim/resume COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh $<TARGET_FILE:culture>
  ${CMAKE_SOURCE_DIR})
set_tests_properties(sim/resume PROPERTIES LABELS slow TIMEOUT 1800)
