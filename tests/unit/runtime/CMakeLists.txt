# Unit tests of the runtime core: .cbin format, disassembler, verifier VM, dialogue engine,
# strategies and outcomes.
add_executable(runtime_core_tests
  main.cpp
  serialize_test.cpp
  disassemble_test.cpp
  vm_test.cpp
  dialogue_test.cpp
  fast_path_test.cpp
  tables_test.cpp
  text_test.cpp
  seeds_test.cpp
)
target_link_libraries(runtime_core_tests PRIVATE culture_agents culture_dialogue culture_vm culture_model
  culture_random doctest::doctest culture_warnings)
add_test(NAME runtime_core COMMAND runtime_core_tests)
