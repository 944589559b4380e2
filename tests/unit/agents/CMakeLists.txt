# Unit tests of culture_agents: agent descriptions (inline, JSON), defaults, the population drawer
# and its seeding rule. The seat culture is built by hand (tests/unit/runtime/test_cultures.h).
add_executable(agents_tests
  main.cpp
  agent_spec_test.cpp
  population_test.cpp
)
target_include_directories(agents_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit/runtime)
target_link_libraries(agents_tests PRIVATE culture_agents culture_model doctest::doctest
  culture_warnings)
add_test(NAME agents_unit COMMAND agents_tests)
