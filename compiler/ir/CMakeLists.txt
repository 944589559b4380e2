# culture_ir: the checked culture (sema's output, codegen's input) and its text dump.
add_library(culture_ir
  src/dump_ir.cpp
)
target_include_directories(culture_ir PUBLIC include)
target_link_libraries(culture_ir PUBLIC culture_diagnostics PRIVATE culture_fmt culture_warnings)
