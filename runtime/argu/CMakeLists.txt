# culture_argu: the argumentation reasoning engine (frameworks, grounded / complete / preferred /
# stable semantics, acceptance, witnesses, ICCMA file readers) over plain frameworks: it knows
# nothing of cultures (dialogue::framework_of maps one). The exact search uses CaDiCaL (Debian
# libcadical-dev, static).
if(NOT CULTURE_WASM) # there, built from Debian's source package (cmake/wasm.cmake)
  find_library(CADICAL_LIBRARY NAMES cadical REQUIRED)
  find_path(CADICAL_INCLUDE_DIR NAMES cadical.hpp REQUIRED)
endif()

add_library(culture_argu
  src/acceptance.cpp
  src/check.cpp
  src/complete_search.cpp
  src/encoding.cpp
  src/framework.cpp
  src/grounded.cpp
  src/ideal.cpp
  src/line_reader.cpp
  src/read.cpp
  src/residual.cpp
  src/sat_solver.cpp
  src/solve.cpp
  src/task.cpp
  src/workspace.cpp
)
target_include_directories(culture_argu PUBLIC include PRIVATE src)
target_include_directories(culture_argu SYSTEM PRIVATE ${CADICAL_INCLUDE_DIR})
target_link_libraries(culture_argu PUBLIC culture_base PRIVATE ${CADICAL_LIBRARY} culture_fmt culture_warnings)
