# culture_lsp: the Language Server Protocol server of `culture lsp` (framing, documents,
# diagnostics, hover, definition, completion, symbols) over the compiler's libraries.
add_library(culture_lsp
  src/server.cpp
  src/transport.cpp
  src/skim.cpp
  src/text.cpp
  src/workspace.cpp
  src/index.cpp
  src/shared.cpp
  src/diagnostics.cpp
  src/hover.cpp
  src/navigation.cpp
  src/completion.cpp
  src/document.cpp
)
target_include_directories(culture_lsp PUBLIC include PRIVATE src)
target_link_libraries(culture_lsp PUBLIC culture_compiler nlohmann_json::nlohmann_json PRIVATE culture_expect culture_sema culture_syntax culture_io
  culture_diagnostics culture_model nlohmann_json::nlohmann_json culture_fmt culture_warnings)
