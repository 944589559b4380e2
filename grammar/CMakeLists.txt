# culture_grammar: the parser ANTLR generates from Culture.g4 at build time. Generated code gets
# relaxed warnings and is seen only by compiler/syntax (the AST builder). lazy_init.cmake moves
# the generated one-time initialisation from start-up to first use (see there).
#
# The pinned pair (README "ANTLR" in this folder): Debian 12's tool `antlr4` 4.7.2 and C++
# runtime `libantlr4-runtime-dev` 4.9. ANTLR promises nothing across versions; this pair is the
# one the tests run on, with two known differences handled here and nowhere else:
#   1. the 4.7.2 generator writes u8"" literals into std::string tables: -fno-char8_t below;
#   2. Clang rejects the 4.9 headers (the one header workaround below).
# Any other version is refused at configure time rather than failing somewhere in the build.
set(CULTURE_ANTLR_TOOL_VERSION 4.7.2)
set(CULTURE_ANTLR_RUNTIME_VERSION 4.9)
if(NOT CULTURE_WASM) # there, built from Debian's source package of the same version (cmake/wasm.cmake)
  find_package(antlr4-runtime ${CULTURE_ANTLR_RUNTIME_VERSION} EXACT REQUIRED)
endif()
find_program(ANTLR4_TOOL antlr4 REQUIRED)
execute_process(COMMAND ${ANTLR4_TOOL} OUTPUT_VARIABLE culture_antlr_banner
  ERROR_VARIABLE culture_antlr_banner RESULT_VARIABLE culture_antlr_status)
string(REGEX MATCH "Version ([0-9.]+)" culture_antlr_match "${culture_antlr_banner}")
if(NOT CMAKE_MATCH_1 STREQUAL CULTURE_ANTLR_TOOL_VERSION)
  message(FATAL_ERROR "ANTLR tool ${ANTLR4_TOOL} reports version '${CMAKE_MATCH_1}'; the "
    "grammar is built with ${CULTURE_ANTLR_TOOL_VERSION} against runtime "
    "${CULTURE_ANTLR_RUNTIME_VERSION} (Debian 12 packages antlr4 and libantlr4-runtime-dev, see "
    "grammar/README.md)")
endif()

set(CULTURE_GRAMMAR_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(CULTURE_GRAMMAR_SOURCES
  ${CULTURE_GRAMMAR_OUT}/CultureLexer.cpp
  ${CULTURE_GRAMMAR_OUT}/CultureParser.cpp)
set(CULTURE_GRAMMAR_HEADERS
  ${CULTURE_GRAMMAR_OUT}/CultureLexer.h
  ${CULTURE_GRAMMAR_OUT}/CultureParser.h)

add_custom_command(
  OUTPUT ${CULTURE_GRAMMAR_SOURCES} ${CULTURE_GRAMMAR_HEADERS}
  COMMAND ${ANTLR4_TOOL} -Dlanguage=Cpp -no-listener -no-visitor -package culture_grammar
          -Xexact-output-dir -o ${CULTURE_GRAMMAR_OUT} ${CMAKE_CURRENT_SOURCE_DIR}/Culture.g4
  COMMAND ${CMAKE_COMMAND} -DFILE=${CULTURE_GRAMMAR_OUT}/CultureLexer.cpp -DCLASS=CultureLexer
          -P ${CMAKE_CURRENT_SOURCE_DIR}/lazy_init.cmake
  COMMAND ${CMAKE_COMMAND} -DFILE=${CULTURE_GRAMMAR_OUT}/CultureParser.cpp -DCLASS=CultureParser
          -P ${CMAKE_CURRENT_SOURCE_DIR}/lazy_init.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Culture.g4 ${CMAKE_CURRENT_SOURCE_DIR}/lazy_init.cmake
  COMMENT "Generating the culture parser with ANTLR"
  VERBATIM)

# The one header workaround. Vocabulary declares `Vocabulary() = default;` over const
# std::vector members; libstdc++'s vector has a defaulted (not user-provided) default
# constructor, so by the standard that constructor is deleted, and Clang says so when the inline
# InterpreterData() {} uses it (GCC accepts). Clang builds (the fuzz targets) therefore read a
# copy of the headers whose Vocabulary constructor value-initialises the members: the same
# object, and no change to the installed library's ABI (the constructor is inline).
# Emscripten's libc++ has a user-provided vector(): no workaround there.
set(CULTURE_ANTLR_INCLUDE ${ANTLR4_INCLUDE_DIR})
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND NOT CULTURE_WASM)
  set(CULTURE_ANTLR_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/antlr4-runtime-clang)
  file(COPY ${ANTLR4_INCLUDE_DIR}/ DESTINATION ${CULTURE_ANTLR_INCLUDE})
  file(READ ${ANTLR4_INCLUDE_DIR}/Vocabulary.h culture_vocabulary)
  string(REPLACE "Vocabulary() = default;"
    "Vocabulary() : _literalNames(), _symbolicNames(), _displayNames() {}"
    culture_patched "${culture_vocabulary}")
  if(culture_patched STREQUAL culture_vocabulary)
    message(FATAL_ERROR "${ANTLR4_INCLUDE_DIR}/Vocabulary.h: the line the Clang workaround "
      "replaces (Vocabulary() = default;) is not there: not the pinned runtime?")
  endif()
  file(WRITE ${CULTURE_ANTLR_INCLUDE}/Vocabulary.h "${culture_patched}")
endif()

add_library(culture_grammar STATIC ${CULTURE_GRAMMAR_SOURCES})
target_include_directories(culture_grammar SYSTEM BEFORE PUBLIC ${CULTURE_GRAMMAR_OUT}
  ${CULTURE_ANTLR_INCLUDE})
# The 4.7.2 generator writes u8"" literals into std::string tables (C++17 meaning).
target_compile_options(culture_grammar PRIVATE -w -fno-char8_t)
# The static runtime: a shared one costs every process of the driver (`culture solve` included)
# thousands of symbol relocations at start-up.
# The static runtime for the driver, the shared one for a shared object (cmake/archives.cmake).
target_link_libraries(culture_grammar PUBLIC "$<IF:${culture_link_shared},antlr4_shared,antlr4_static>")
set_target_properties(culture_grammar PROPERTIES POSITION_INDEPENDENT_CODE ON)
