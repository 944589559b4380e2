# culture_model: the compiled-culture data model, opcode table, .cbin format, disassembler.
add_library(culture_model
  src/culture.cpp
  src/expand.cpp
  src/serialize_write.cpp
  src/serialize_read.cpp
  src/serialize_check.cpp
  src/disassemble.cpp
)
target_include_directories(culture_model PUBLIC include)
# xxHash (Debian libxxhash-dev): the .cbin checksum; static when Debian's archive is there.
if(NOT CULTURE_WASM) # there, header-only (cmake/wasm.cmake)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
  culture_prefer_archives(CULTURE_XXHASH PkgConfig::XXHASH xxhash) # cmake/archives.cmake
endif()
target_link_libraries(culture_model PUBLIC culture_fmt PRIVATE culture_base culture_io ${CULTURE_XXHASH}
  culture_warnings)
