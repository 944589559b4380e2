# culture_syntax: source text -> AST. The only library that sees ANTLR (privately).
add_library(culture_syntax
  src/parse.cpp
  src/error_listener.cpp
  src/token_checks.cpp
  src/transform_decl.cpp
  src/transform_expr.cpp
  src/transform_values.cpp
  src/dump_ast.cpp
)
target_include_directories(culture_syntax PUBLIC include PRIVATE src)
target_link_libraries(culture_syntax PUBLIC culture_diagnostics PRIVATE culture_grammar culture_base culture_fmt
  culture_warnings)
