# Golden tests: one CTest test per case of tests/golden/{good,bad} and per generated malformed
# input (run.py --list), plus one test that every diagnostic code has a bad case.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(GOLDEN_RUNNER ${CMAKE_CURRENT_SOURCE_DIR}/run.py)
execute_process(COMMAND ${Python3_EXECUTABLE} ${GOLDEN_RUNNER} --list
  OUTPUT_VARIABLE golden_listing RESULT_VARIABLE golden_status)
if(NOT golden_status EQUAL 0)
  message(FATAL_ERROR "tests/golden/run.py --list failed")
endif()
# Adding or removing a case re-runs CMake (the folders' timestamps change).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${GOLDEN_RUNNER} ${CMAKE_CURRENT_SOURCE_DIR}/good ${CMAKE_CURRENT_SOURCE_DIR}/bad
  ${CMAKE_SOURCE_DIR}/examples)

string(REPLACE "\n" ";" golden_lines "${golden_listing}")
foreach(line IN LISTS golden_lines)
  if(line STREQUAL "")
    continue()
  endif()
  separate_arguments(fields UNIX_COMMAND "${line}")
  list(GET fields 0 case)
  add_test(NAME golden/${case}
    COMMAND ${Python3_EXECUTABLE} ${GOLDEN_RUNNER} --culture $<TARGET_FILE:culture> --case ${case})
  set_tests_properties(golden/${case} PROPERTIES LABELS golden)
  list(LENGTH fields field_count)
  if(field_count GREATER 1)
    set_tests_properties(golden/${case} PROPERTIES LABELS "golden;slow")
  endif()
endforeach()

add_test(NAME golden/coverage COMMAND ${Python3_EXECUTABLE} ${GOLDEN_RUNNER} --coverage)
set_tests_properties(golden/coverage PROPERTIES LABELS golden)
