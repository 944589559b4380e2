# Compiler unit tests: parse, check, codegen, expansion, warnings, robustness, export.
add_executable(compiler_tests
  test_main.cpp
  helpers.h
  test_seat.cpp
  test_type_errors.cpp
  test_codegen.cpp
  test_templates.cpp
  test_attacks.cpp
  test_imports.cpp
  test_warnings.cpp
  test_robustness.cpp
  test_export.cpp
  test_mutations.cpp
  test_vm_differential.cpp
  test_hypothesis_sentences.cpp
)
# The stages and the VM too: the differential test runs the bytecode against the IR it came from.
target_link_libraries(compiler_tests PRIVATE culture_compiler culture_export culture_model
  culture_syntax culture_sema culture_codegen culture_vm doctest::doctest culture_fmt
  culture_warnings culture_explain)
target_compile_definitions(compiler_tests PRIVATE
  CULTURE_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples"
  CULTURE_SIM_CULTURES_DIR="${CMAKE_SOURCE_DIR}/sim/cultures")
add_test(NAME compiler_tests COMMAND compiler_tests)
