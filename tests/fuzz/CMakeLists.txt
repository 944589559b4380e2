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
