# `culture lsp`: golden transcripts of scripted JSON-RPC sessions (cases/*.jsonl against
# cases/*.jsonl.out). After an intended change of output,
#   python3 tests/lsp/golden.py --culture build/culture tests/lsp/cases --update
# rewrites the expectations; review the diff.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME lsp/golden
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden.py --culture $<TARGET_FILE:culture>
          ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set_tests_properties(lsp/golden PROPERTIES LABELS lsp)
# Every example: no diagnostics, and as many motions and arguments in its outline as
# `culture check` counts.
add_test(NAME lsp/examples
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples.py --culture $<TARGET_FILE:culture>)
set_tests_properties(lsp/examples PROPERTIES LABELS lsp)
# The VS Code extension's TextMate grammar, run by a Python TextMate tokenizer over every example
# (no Node needed): comments, strings, numbers and every keyword of grammar/Culture.g4.
add_test(NAME lsp/tmgrammar
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tmgrammar.py ${CMAKE_SOURCE_DIR})
set_tests_properties(lsp/tmgrammar PROPERTIES LABELS lsp)
# A burst of full-text edits of a 1 MB document is analysed once, for its last text.
add_test(NAME lsp/coalesce
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/coalesce.py --culture $<TARGET_FILE:culture>)
set_tests_properties(lsp/coalesce PROPERTIES LABELS lsp)
