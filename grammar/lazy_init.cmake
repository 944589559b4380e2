# Run after ANTLR generates the parser (cmake -P, with FILE and CLASS set): makes the generated
# lexer's or parser's one-time initialisation lazy. The 4.7.2 generator runs it from a static
# object, so every process that links the grammar deserialised both ATNs before main (about
# 5 million instructions, most of `culture solve`'s start-up although solving never parses a
# .culture file). A function-local static in the constructor runs it once, thread-safely, on
# first use instead. Fails loudly if the generated code no longer has the expected shape.
file(READ "${FILE}" text)
set(eager "${CLASS}::Initializer ${CLASS}::_init;")
string(FIND "${text}" "${eager}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "lazy_init.cmake: no '${eager}' in ${FILE}")
endif()
string(REPLACE "${eager}" "" text "${text}")
string(REGEX MATCH "${CLASS}::${CLASS}\\([A-Za-z]+ \\*input\\) : [A-Za-z]+\\(input\\) {" ctor "${text}")
if(ctor STREQUAL "")
  message(FATAL_ERROR "lazy_init.cmake: no constructor of ${CLASS} in ${FILE}")
endif()
string(REPLACE "${ctor}" "${ctor}\n  static const Initializer lazy_init;\n  (void)lazy_init;" text "${text}")
file(WRITE "${FILE}" "${text}")
