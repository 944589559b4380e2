# Correctness oracles: the study engine's counts against a reference written independently of
# it (plain dialogues and omega, study_oracle_test.cpp), on small studies (seconds, also under
# ASan).
add_executable(oracle_tests
  main.cpp
  study_oracle_test.cpp
)
target_link_libraries(oracle_tests PRIVATE culture_study culture_study_gather culture_compiler
  culture_dialogue culture_agents culture_random doctest::doctest culture_fmt
  culture_warnings)
target_compile_definitions(oracle_tests PRIVATE CULTURE_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples")
add_test(NAME oracle_study COMMAND oracle_tests)
