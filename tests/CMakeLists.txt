# Unit tests (doctest), golden tests, conformance tests, fuzz targets and benchmarks.
add_subdirectory(golden)
add_subdirectory(bench)
if(CULTURE_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(unit/argu)
add_subdirectory(unit/runtime)
add_subdirectory(unit/results)
add_subdirectory(study)
add_subdirectory(oracle)
add_subdirectory(conformance)
add_subdirectory(unit/agents)
add_subdirectory(unit/experiment)
add_subdirectory(unit/play)
add_subdirectory(repl)
add_subdirectory(lsp)
add_subdirectory(unit/compiler)
add_subdirectory(unit/sim)
add_subdirectory(browser)
add_subdirectory(sim)
add_subdirectory(cli)

# The library layering (README "Architecture"): CMake links and #includes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/check.py
  ${CMAKE_SOURCE_DIR})
# ...and it fails on a back-edge into sim/ (the study runner linking the simulator) or the
# simulator's library linking the REPL.
add_test(NAME layering_catches_sim_back_edge COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/layering/check.py ${CMAKE_SOURCE_DIR} --inject culture_study culture_sim)
add_test(NAME layering_catches_sim_repl COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/layering/check.py ${CMAKE_SOURCE_DIR} --inject culture_sim culture_repl)
set_tests_properties(layering_catches_sim_back_edge layering_catches_sim_repl PROPERTIES WILL_FAIL TRUE)

# `culture export --format svg|png` through Graphviz (installed by .ci/install-deps).
add_test(NAME export/graphviz COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/export/graphviz.sh
  $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/export-work)
# `culture export --format json`: the verifiers' source text when compiled from source only.
add_test(NAME export/json_source COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/export/json_source.sh
  $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/export-json-work)

# The installed toolchain, moved and with the source and build trees hidden (tests/install).
add_test(NAME install/relocate COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/relocate.sh
  ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
# The exports read by the neighbours' tools (clingo with ASPARTIX-style encodings, networkx)
# agree with `culture solve` on every example (tests/export/interchange.py).
add_test(NAME export/interchange COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/export/interchange.py $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR}/examples
  ${CMAKE_CURRENT_BINARY_DIR}/interchange-work)
