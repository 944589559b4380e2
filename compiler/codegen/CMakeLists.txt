# culture_codegen: culture IR -> model::Culture (bytecode, line table, disclosure, expansion).
add_library(culture_codegen
  src/generate.cpp
  src/emit_chunk.cpp
)
target_include_directories(culture_codegen PUBLIC include PRIVATE src)
target_link_libraries(culture_codegen PUBLIC culture_ir culture_model PRIVATE culture_warnings)
