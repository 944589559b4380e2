# Browser tests: the `culture sim --html` replay in headless Chromium (playwright-core from npm).
add_test(NAME browser/replay
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(browser/replay PROPERTIES LABELS browser TIMEOUT 300)
