# Golden transcripts of scripted REPL sessions (cases/*.repl) and `culture play` runs
# (../play/cases/*.play), and the REPL under a real terminal (tmux).
#   python3 tests/repl/golden.py --culture build/culture tests/repl/cases tests/play/cases --update
# rewrites the expectations; review the diff.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME repl_golden
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden.py --culture $<TARGET_FILE:culture>
          ${CMAKE_CURRENT_SOURCE_DIR}/cases)
add_test(NAME play_golden
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden.py --culture $<TARGET_FILE:culture>
          ${CMAKE_SOURCE_DIR}/tests/play/cases)
add_test(NAME repl_tmux
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tmux_test.sh $<TARGET_FILE:culture>
          ${CMAKE_SOURCE_DIR}/examples/seat.culture)
# The list of strategies grows, so an unknown strategy is checked by its message's start and
# its exit code rather than by a golden file.
add_test(NAME play_unknown_strategy
  COMMAND sh -c "\"$1\" play \"$2\" --pro belle --opp cadence --strategy sneaky 2>&1; echo exit=$?"
          sh $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR}/examples/seat.culture)
set_tests_properties(play_unknown_strategy PROPERTIES
  PASS_REGULAR_EXPRESSION "culture play: error: unknown strategy 'sneaky' \\(strategies: random, min_cost, offensive, defensive.*exit=2")
