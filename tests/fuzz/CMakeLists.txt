# libFuzzer targets; configured only with -DCULTURE_FUZZ=ON and clang (see `make fuzz`).

# Clang and the ANTLR headers: grammar/CMakeLists.txt holds the one workaround for every target.

add_executable(fuzz_compile fuzz_compile.cpp)
target_link_libraries(fuzz_compile PRIVATE culture_compiler culture_warnings)
target_link_options(fuzz_compile PRIVATE -fsanitize=fuzzer)

# fuzz_load: the .cbin loader and the runtime on whatever it accepts.
add_executable(fuzz_load fuzz_load.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
target_link_libraries(fuzz_load PRIVATE culture_dialogue culture_vm culture_model
  PkgConfig::XXHASH culture_warnings)
target_link_options(fuzz_load PRIVATE -fsanitize=fuzzer)

# fuzz_agents, fuzz_iccma, fuzz_repl: the other readers (agents JSON and specs, ICCMA files,
# REPL scripts). The first and the last read against an example culture compiled at start.
add_executable(fuzz_agents fuzz_agents.cpp)
target_link_libraries(fuzz_agents PRIVATE culture_agents culture_compiler culture_warnings)
add_executable(fuzz_iccma fuzz_iccma.cpp)
target_link_libraries(fuzz_iccma PRIVATE culture_argu culture_warnings)
add_executable(fuzz_repl fuzz_repl.cpp)
target_link_libraries(fuzz_repl PRIVATE culture_repl culture_compiler culture_warnings)
foreach(target fuzz_agents fuzz_repl)
  target_compile_definitions(${target} PRIVATE CULTURE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
foreach(target fuzz_agents fuzz_iccma fuzz_repl)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# fuzz_store: the results store's reader on mutated stores (bytes and values), built from a
# culture study's store written at start.
add_executable(fuzz_store fuzz_store.cpp)
target_link_libraries(fuzz_store PRIVATE culture_results culture_study culture_study_gather
  culture_warnings)
target_link_options(fuzz_store PRIVATE -fsanitize=fuzzer)

# fuzz_scenario: scenario files (TOML), then the draws and a few steps of the world on what the
# reader accepts.
add_executable(fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE culture_sim culture_warnings)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
