# culture_expect: evaluates a culture's `expect` declarations (`culture test`, the language
# server): the full-information outcome with its witness, or a dialogue under a strategy.
add_library(culture_expect
  src/evaluate.cpp
  src/why.cpp
)
target_include_directories(culture_expect PUBLIC include PRIVATE src)
target_link_libraries(culture_expect PUBLIC culture_compiler culture_diagnostics culture_ir
  culture_model PRIVATE culture_dialogue culture_explain culture_argu culture_vm
  culture_base culture_fmt culture_warnings)
