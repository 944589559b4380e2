# `culture lsp`: golden transcripts of scripted JSON-RPC sessions (cases/*.jsonl against
# cases/*.jsonl.out). After an intended change of output,
#   python3 tests/lsp/golden.py --culture build/culture tests/lsp/cases --update
# rewrites the expectations; review the diff.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME lsp/golden
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden.py --culture $<TARGET_FILE:culture>
          ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set_tests_properties(lsp/golden PROPERTIES LABELS lsp)
