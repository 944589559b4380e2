# Unit tests of the explanations and the REPL engine.
# The seat culture is built by hand (tests/unit/runtime/test_cultures.h) so these tests do not
# need the compiler.
add_executable(play_tests
  main.cpp
  explain_test.cpp
  phrasing_test.cpp
  session_test.cpp
)
target_include_directories(play_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit/runtime)
target_link_libraries(play_tests PRIVATE culture_repl culture_explain culture_dialogue
  culture_model doctest::doctest culture_warnings)
add_test(NAME play_unit COMMAND play_tests)
