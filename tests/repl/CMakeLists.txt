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
