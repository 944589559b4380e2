# The WebAssembly configuration (-DCULTURE_WASM=ON under `emcmake cmake`): the compiler and the
# runtime built with Emscripten into one module for the playground (playground/). It replaces the
# host libraries the native build finds with targets of the same names:
#   - header-only libraries (fmt with FMT_HEADER_ONLY, nlohmann/json, xxHash with XXH_INLINE_ALL,
#     utfcpp for the ANTLR runtime) read from Debian's /usr/include through a folder of links to
#     exactly those headers: putting /usr/include itself on the path would bring in glibc's;
#   - the ANTLR C++ runtime (4.9) and CaDiCaL (1.5.3) compiled from Debian's source packages,
#     which .ci/install-deps unpacks (apt-get source) into CULTURE_WASM_SOURCES, outside the tree.
# Left out: the results store (SQLite), studies on threads and MPI, the REPL (libedit), the boat
# simulator and the driver; the playground has its own small in-memory study (compiler/serve).
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "CULTURE_WASM needs the Emscripten toolchain: emcmake cmake -S . -B build-wasm "
    "-DCULTURE_WASM=ON (Debian package emscripten; .ci/install-deps installs it)")
endif()
# For every target, the ANTLR runtime and CaDiCaL included (ANTLR parses by throwing and
# catching: compiled without exceptions, its catch clauses would be dropped). Exceptions are
# WebAssembly exceptions (Chromium and Node 20 have them), which cost far less code and time
# than Emscripten's JavaScript ones. -O2 whatever the build type: emcc's -Os (and -Oz) also
# turns all inlining off (INLINING_LIMIT): at -Os a re-check of boat.culture took 70-84 ms in
# the page, at -O2 19 ms, for a module of 2.9 MB instead of 2.0 (the page stays under 4 MB).
foreach(config RELEASE MINSIZEREL RELWITHDEBINFO)
  set(CMAKE_CXX_FLAGS_${config} "-O2 -DNDEBUG")
endforeach()
add_compile_options(-fwasm-exceptions)
add_link_options(-fwasm-exceptions)
set(culture_link_shared 0) # cmake/archives.cmake's choice: always the static libraries here

set(CULTURE_WASM_SOURCES /var/cache/culture-wasm CACHE PATH
  "Where .ci/install-deps unpacked the Debian sources of antlr4-cpp-runtime and cadical")
foreach(dir antlr4/runtime/src cadical/src)
  if(NOT IS_DIRECTORY ${CULTURE_WASM_SOURCES}/${dir})
    message(FATAL_ERROR "${CULTURE_WASM_SOURCES}/${dir} not found: run .ci/install-deps (it "
      "unpacks the Debian source packages antlr4-cpp-runtime and cadical there)")
  endif()
endforeach()

# Links to the header-only host libraries, and nothing else of /usr/include.
set(culture_host_headers ${CMAKE_BINARY_DIR}/host-headers)
file(MAKE_DIRECTORY ${culture_host_headers})
foreach(entry fmt nlohmann xxhash.h utf8cpp)
  if(NOT EXISTS /usr/include/${entry})
    message(FATAL_ERROR "/usr/include/${entry} not found (Debian packages libfmt-dev, "
      "nlohmann-json3-dev, libxxhash-dev, libutfcpp-dev)")
  endif()
  file(CREATE_LINK /usr/include/${entry} ${culture_host_headers}/${entry} SYMBOLIC)
endforeach()

add_library(culture_fmt INTERFACE)
target_include_directories(culture_fmt SYSTEM INTERFACE ${culture_host_headers})
target_compile_definitions(culture_fmt INTERFACE FMT_HEADER_ONLY)
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE ${culture_host_headers})
add_library(culture_xxhash INTERFACE)
target_include_directories(culture_xxhash SYSTEM INTERFACE ${culture_host_headers})
target_compile_definitions(culture_xxhash INTERFACE XXH_INLINE_ALL)
set(CULTURE_XXHASH culture_xxhash)

# The ANTLR runtime as Debian builds it (its CMakeLists: every .cpp of these folders).
set(culture_antlr ${CULTURE_WASM_SOURCES}/antlr4/runtime/src)
file(GLOB culture_antlr_sources CONFIGURE_DEPENDS
  ${culture_antlr}/*.cpp ${culture_antlr}/atn/*.cpp ${culture_antlr}/dfa/*.cpp
  ${culture_antlr}/misc/*.cpp ${culture_antlr}/support/*.cpp ${culture_antlr}/tree/*.cpp
  ${culture_antlr}/tree/pattern/*.cpp ${culture_antlr}/tree/xpath/*.cpp)
add_library(antlr4_static STATIC ${culture_antlr_sources})
target_include_directories(antlr4_static SYSTEM PUBLIC ${culture_antlr}
  PRIVATE ${culture_host_headers}/utf8cpp)
target_compile_options(antlr4_static PRIVATE -w)
# C++11, as Debian builds it: under C++17 its sources declare string_view overloads its
# (patched) headers do not have.
set_target_properties(antlr4_static PROPERTIES CXX_STANDARD 11)
set(ANTLR4_INCLUDE_DIR ${culture_antlr})

# CaDiCaL without its two programs (cadical.cpp, mobical.cpp) and without build.hpp (NBUILD:
# the version string is its built-in one).
set(culture_cadical ${CULTURE_WASM_SOURCES}/cadical/src)
file(GLOB culture_cadical_sources CONFIGURE_DEPENDS ${culture_cadical}/*.cpp)
list(REMOVE_ITEM culture_cadical_sources ${culture_cadical}/cadical.cpp ${culture_cadical}/mobical.cpp)
add_library(culture_cadical STATIC ${culture_cadical_sources})
target_include_directories(culture_cadical SYSTEM INTERFACE ${culture_cadical})
target_compile_definitions(culture_cadical PRIVATE NBUILD NDEBUG)
target_compile_options(culture_cadical PRIVATE -w)
set(CADICAL_LIBRARY culture_cadical)
set(CADICAL_INCLUDE_DIR ${culture_cadical})

