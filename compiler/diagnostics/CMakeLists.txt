# culture_diagnostics: source files, positions, diagnostic values and their rendering. The code
# list is compiler/diagnostics.def (one level up), included through the PUBLIC include path.
add_library(culture_diagnostics
  src/source.cpp
  src/diagnostic.cpp
  src/render.cpp
)
target_include_directories(culture_diagnostics PUBLIC include ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(culture_diagnostics PUBLIC culture_fmt PRIVATE culture_base culture_warnings)
