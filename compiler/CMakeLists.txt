# Compiler libraries and the `culture` driver. One library per stage, dependencies one way:
#
#   culture_compiler (compile.h: the pipeline)
#     ├─> culture_export      model::Culture -> i23 / apx / dot / json / af text
#     ├─> culture_codegen     culture IR -> model::Culture (bytecode, expansion)
#     ├─> culture_sema        AST -> culture IR (imports, names, types, attacks, warnings)
#     │     └─> culture_ir    the culture IR and its dump
#     └─> culture_syntax      text -> AST (sees culture_grammar, i.e. ANTLR, privately)
#           └─> culture_diagnostics
#   culture_expect (evaluates `expect`: culture test) ─> culture_compiler, runtime dialogues
#   culture_lsp (the language server) ─> culture_compiler, culture_expect, culture_sema, ...
add_subdirectory(diagnostics)
add_subdirectory(syntax)
add_subdirectory(ir)
add_subdirectory(sema)
add_subdirectory(codegen)
add_subdirectory(export)

add_library(culture_compiler
  src/compile.cpp
  src/draw_cases.cpp
  src/population_arguments.cpp
  src/population_check.cpp
)
target_include_directories(culture_compiler PUBLIC include)
target_link_libraries(culture_compiler PUBLIC culture_diagnostics culture_model culture_ir
  PRIVATE culture_syntax culture_sema culture_codegen culture_agents culture_vm culture_dialogue
  culture_base
  culture_io culture_fmt culture_warnings)

add_subdirectory(expect)
add_subdirectory(lsp)
add_subdirectory(serve)
if(NOT CULTURE_WASM) # the WebAssembly build has the playground's entry point instead
  add_subdirectory(driver)
endif()
