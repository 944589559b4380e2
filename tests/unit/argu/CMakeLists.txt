# Unit and property tests of the argumentation engine and the random culture generator.
add_executable(argu_tests
  test_main.cpp
  test_bitset_task.cpp
  test_random_culture.cpp
  test_read.cpp
  test_semantics.cpp
)
target_link_libraries(argu_tests PRIVATE culture_argu culture_agents culture_random doctest::doctest culture_warnings)
add_test(NAME argu_tests COMMAND argu_tests)
