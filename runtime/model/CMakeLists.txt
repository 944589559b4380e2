# culture_model: the compiled-culture data model, opcode table, .cbin format, disassembler.
add_library(culture_model
  src/culture.cpp
  src/expand.cpp
  src/serialize.cpp
  src/disassemble.cpp
)
target_include_directories(culture_model PUBLIC include)
target_link_libraries(culture_model PUBLIC culture_fmt PRIVATE culture_io culture_warnings)
