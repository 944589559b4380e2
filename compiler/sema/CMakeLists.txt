# culture_sema: AST -> culture IR (imports, names, types, helpers/templates, attacks, warnings).
add_library(culture_sema
  src/check.cpp
  src/modules.cpp
  src/check_types.cpp
  src/check_expr.cpp
  src/check_arguments.cpp
  src/check_attacks.cpp
  src/check_agents.cpp
  src/check_declarations.cpp
  src/check_expectations.cpp
  src/evaluate.cpp
  src/warnings.cpp
  src/stdlib_hint.cpp
)
target_include_directories(culture_sema PUBLIC include PRIVATE src)
# culture_model for culture/model/arith.h: the integer meaning of the verifier operations.
target_link_libraries(culture_sema PUBLIC culture_ir culture_syntax PRIVATE culture_model
  culture_base culture_io culture_fmt culture_warnings)
