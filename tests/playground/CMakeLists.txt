# The playground's tests (WebAssembly build only, CULTURE_WASM): the same answers as the native
# command line, and the page in headless Chromium. Both compare with a native `culture`:
# -DCULTURE_NATIVE=PATH (the Makefile's test-wasm passes build/culture).
set(CULTURE_NATIVE "" CACHE FILEPATH "A native culture binary the playground's answers are compared with")
find_program(CULTURE_NODE node REQUIRED)
if(NOT CULTURE_NATIVE)
  message(STATUS "CULTURE_NATIVE not set: the playground's tests are not added")
  return()
endif()
add_test(NAME playground/same_answers
  COMMAND ${CULTURE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/same_answers.mjs $<TARGET_FILE:culture_wasm>
    ${CULTURE_NATIVE} ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/answers-work)
set_tests_properties(playground/same_answers PROPERTIES TIMEOUT 300)
add_test(NAME playground/page
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${CMAKE_BINARY_DIR}/playground.html ${CULTURE_NATIVE}
    ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/page-work)
set_tests_properties(playground/page PROPERTIES LABELS browser TIMEOUT 300 RUN_SERIAL TRUE)
