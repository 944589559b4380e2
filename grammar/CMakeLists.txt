# culture_grammar: the parser ANTLR generates from Culture.g4 at build time (Debian's antlr4
# 4.7.2 tool; its output builds against the packaged C++ runtime 4.9). Generated code gets
# relaxed warnings and is seen only by compiler/syntax (the AST builder). lazy_init.cmake moves
# the generated one-time initialisation from start-up to first use (see there).
find_package(antlr4-runtime REQUIRED)
find_program(ANTLR4_TOOL antlr4 REQUIRED)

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

# Clang rejects one inline constructor of the packaged 4.9 headers (InterpreterData() {} needs
# a deleted Vocabulary default constructor; GCC never instantiates it). For Clang builds (the
# fuzz target) we use a copy of the headers with that one line made `= delete`.
set(CULTURE_ANTLR_INCLUDE ${ANTLR4_INCLUDE_DIR})
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(CULTURE_ANTLR_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/antlr4-runtime-patched)
  file(COPY ${ANTLR4_INCLUDE_DIR}/ DESTINATION ${CULTURE_ANTLR_INCLUDE})
  file(READ ${ANTLR4_INCLUDE_DIR}/misc/InterpreterDataReader.h CULTURE_IDR)
  string(REPLACE "InterpreterData() {};" "InterpreterData() = delete;" CULTURE_IDR "${CULTURE_IDR}")
  file(WRITE ${CULTURE_ANTLR_INCLUDE}/misc/InterpreterDataReader.h "${CULTURE_IDR}")
endif()

add_library(culture_grammar STATIC ${CULTURE_GRAMMAR_SOURCES})
target_include_directories(culture_grammar SYSTEM BEFORE PUBLIC ${CULTURE_GRAMMAR_OUT}
  ${CULTURE_ANTLR_INCLUDE})
# The 4.7.2 generator writes u8"" literals into std::string tables (C++17 meaning).
target_compile_options(culture_grammar PRIVATE -w -fno-char8_t)
# The static runtime: a shared one costs every process of the driver (`culture solve` included)
# thousands of symbol relocations at start-up.
target_link_libraries(culture_grammar PUBLIC antlr4_static)
set_target_properties(culture_grammar PROPERTIES POSITION_INDEPENDENT_CODE ON)
