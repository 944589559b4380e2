# culture_grammar: the parser ANTLR generates from Culture.g4 at build time (Debian's antlr4
# 4.7.2 tool; its output builds against the packaged C++ runtime 4.9). Generated code gets
# relaxed warnings and is seen only by compiler/syntax (the AST builder).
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
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Culture.g4
  COMMENT "Generating the culture parser with ANTLR"
  VERBATIM)

add_library(culture_grammar STATIC ${CULTURE_GRAMMAR_SOURCES})
target_include_directories(culture_grammar SYSTEM PUBLIC ${CULTURE_GRAMMAR_OUT}
  ${ANTLR4_INCLUDE_DIR})
# The 4.7.2 generator writes u8"" literals into std::string tables (C++17 meaning).
target_compile_options(culture_grammar PRIVATE -w -fno-char8_t)
target_link_libraries(culture_grammar PUBLIC antlr4_shared)
set_target_properties(culture_grammar PROPERTIES POSITION_INDEPENDENT_CODE ON)
