# culture_serve: the request/answer engine of `culture serve` (compiler/driver/SERVE.md) and of
# the playground's WebAssembly module (playground/): one implementation for both.
add_library(culture_serve
  src/server.cpp
  src/ops_culture.cpp
  src/ops_solve.cpp
  src/ops_editor.cpp
  src/ops_study.cpp
)
target_include_directories(culture_serve PUBLIC include PRIVATE src)
target_link_libraries(culture_serve PRIVATE culture_compiler culture_lsp culture_expect
  culture_export culture_agents culture_dialogue culture_explain culture_experiment culture_argu
  culture_vm culture_model culture_base nlohmann_json::nlohmann_json culture_fmt culture_warnings)
