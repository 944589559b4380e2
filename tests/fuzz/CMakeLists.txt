# libFuzzer targets; configured only with -DCULTURE_FUZZ=ON and clang (see `make fuzz`).

# Debian's ANTLR 4.9 runtime headers do not compile with clang: Vocabulary's defaulted default
# constructor is deleted (const members), and InterpreterData uses it. Fuzz builds read a copy
# of the headers with that one constructor written out; the installed library is unchanged
# (an inline constructor does not touch the ABI).
find_package(antlr4-runtime REQUIRED)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND TARGET culture_grammar
   AND EXISTS "${ANTLR4_INCLUDE_DIR}/antlr4-runtime.h")
  set(patched_antlr ${CMAKE_BINARY_DIR}/antlr4-runtime-clang)
  if(NOT EXISTS ${patched_antlr}/antlr4-runtime.h)
    file(COPY "${ANTLR4_INCLUDE_DIR}/" DESTINATION ${patched_antlr})
    file(READ ${patched_antlr}/Vocabulary.h vocabulary)
    string(REPLACE "Vocabulary() = default;"
      "Vocabulary() : _literalNames(), _symbolicNames(), _displayNames() {}" vocabulary
      "${vocabulary}")
    file(WRITE ${patched_antlr}/Vocabulary.h "${vocabulary}")
  endif()
  target_include_directories(culture_grammar SYSTEM BEFORE PUBLIC ${patched_antlr})
endif()

add_executable(fuzz_compile fuzz_compile.cpp)
target_link_libraries(fuzz_compile PRIVATE culture_compiler culture_warnings)
target_link_options(fuzz_compile PRIVATE -fsanitize=fuzzer)

# fuzz_load: the .cbin loader and the runtime on whatever it accepts.
add_executable(fuzz_load fuzz_load.cpp)
target_link_libraries(fuzz_load PRIVATE culture_dialogue culture_vm culture_model culture_warnings)
target_link_options(fuzz_load PRIVATE -fsanitize=fuzzer)
