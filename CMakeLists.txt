cmake_minimum_required(VERSION 3.25)
project(culture VERSION 0.1.0 LANGUAGES CXX)

# The culture toolchain. Dependency graph (arrows point at what a library links):
#
#   culture (driver) ──> compiler libs ──> culture_grammar (ANTLR, generated)
#          │                   └─────────> culture_model
#          ├──────────> culture_sim   ──> runtime libs (the boat simulator)
#          └──────────> runtime libs  ──> culture_model
#
# The runtime never links the compiler: it loads compiled cultures (.cbin).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CULTURE_WERROR "Treat warnings as errors" OFF)
option(CULTURE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CULTURE_TSAN "Build with ThreadSanitizer (for the tests labelled threaded)" OFF)
option(CULTURE_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(CULTURE_WASM "The WebAssembly build of the playground (emcmake cmake; cmake/wasm.cmake)" OFF)

# ccache, when installed, makes rebuilds across several checkouts of the tree cheap.
find_program(CULTURE_CCACHE ccache)
if(CULTURE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CULTURE_CCACHE})
endif()

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Warning flags for project code only (generated ANTLR code gets its own, quieter set).
add_library(culture_warnings INTERFACE)
target_compile_options(culture_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
  -Wconversion -Wsign-conversion -Wnull-dereference -Wdouble-promotion -Wformat=2
  -Wimplicit-fallthrough)
if(CULTURE_WERROR)
  target_compile_options(culture_warnings INTERFACE -Werror)
endif()
# GCC 12 at -O2 with -fsanitize=thread reports a "potential null pointer dereference" inside
# CLI11's CLI::detail::split (StringTools.hpp, a vector<string> reallocation) wherever GCC
# inlines it (cmd_results.cpp, cmd_completion.cpp, ... as inlining moves): a false positive in a
# library header that stopped `make test-tsan`. The TSan build drops that one warning (it comes
# after -Wnull-dereference, so it wins); the Release and ASan builds keep it for all our code.
if(CULTURE_TSAN AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(culture_warnings INTERFACE -Wno-null-dereference)
endif()

if(CULTURE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CULTURE_TSAN)
  if(CULTURE_SANITIZE)
    message(FATAL_ERROR "CULTURE_TSAN and CULTURE_SANITIZE cannot be combined (use two builds)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(CULTURE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The Python module (python/, `import culture`) is a shared object, so every library it links is
# compiled as position-independent code: -fPIC, with -fno-semantic-interposition so that calls
# within a library still inline and bind locally as under Debian's default -fPIE (the driver's
# speed is unchanged; python/README.md has the figures). Off under the sanitizers: a module
# built with them cannot load in a plain interpreter.
# Built for Debian's interpreter by default, the one python3-numpy and the other python3-*
# packages install into (a pyenv or venv python3 may come first on PATH); -DPython_EXECUTABLE=...
# builds for another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter the Python module is for")
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(pybind11_FOUND AND NOT CULTURE_WASM AND NOT CULTURE_SANITIZE AND NOT CULTURE_TSAN AND NOT CULTURE_FUZZ)
  set(culture_python_default ON)
else()
  set(culture_python_default OFF)
endif()
option(CULTURE_PYTHON "Build the Python module (python/; needs pybind11-dev and python3-dev)"
  ${culture_python_default})
if(CULTURE_PYTHON AND (CULTURE_SANITIZE OR CULTURE_TSAN OR CULTURE_FUZZ))
  message(FATAL_ERROR "CULTURE_PYTHON cannot be combined with the sanitizer builds")
endif()
if(CULTURE_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

if(CULTURE_WASM)
  include(cmake/wasm.cmake) # the same targets, for Emscripten
else()
  find_package(fmt REQUIRED) # linked statically as culture_fmt: see cmake/archives.cmake
  include(cmake/archives.cmake)
  find_package(CLI11 REQUIRED)
  find_package(doctest REQUIRED)
  find_package(nlohmann_json REQUIRED)
endif()
# Eigen is found where it is used (sim/CMakeLists.txt), not required by the whole tree.

# The version's one source is project(VERSION) above: culture/version.h (target culture_version)
# gives it to the code, and tests get it as ${PROJECT_VERSION}.
configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/culture/version.h @ONLY)
add_library(culture_version INTERFACE)
target_include_directories(culture_version INTERFACE ${CMAKE_BINARY_DIR}/generated)


enable_testing()

# The WebAssembly build: the compiler's and the runtime's libraries, the playground page and its
# tests (tests/playground), nothing else.
if(CULTURE_WASM)
  add_subdirectory(runtime)
  add_subdirectory(grammar)
  add_subdirectory(compiler)
  add_subdirectory(playground)
  add_subdirectory(tests/playground)
  return()
endif()

add_subdirectory(runtime)
add_subdirectory(sim)
add_subdirectory(grammar)
add_subdirectory(compiler)
add_subdirectory(tests)
if(CULTURE_PYTHON)
  add_subdirectory(python)
endif()

# Data (stdlib, plotting scripts, examples) is found beside the executable at run time
# (runtime/base/include/culture/base/resources.h): cmake/install.cmake lays build/share/culture
# out like an installed tree and holds the install rules and the Debian package (CPack).
include(cmake/install.cmake)
