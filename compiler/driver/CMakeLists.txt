# The `culture` driver binary. Each subcommand is one cmd_<name>.cpp file; list it here and in
# command_list.def.
add_executable(culture
  main.cpp
  load_culture.cpp
  cmd_check.cpp
  cmd_build.cpp
  cmd_dump.cpp
  cmd_export.cpp
  cmd_solve.cpp
)
target_include_directories(culture PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(culture PRIVATE culture_model culture_argu culture_io culture_version
  CLI11::CLI11 culture_fmt culture_warnings)
set_target_properties(culture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# Start-up is most of a one-query `culture solve`, so the driver is linked fully static: no
# dynamic loader, no relocations, fewer pages faulted in (perf stat, one dense 100-argument
# DS-PR query: 11 ms of CPU static, 15 ms as a PIE with libc shared). glibc's static libc still
# loads its NSS modules for libedit's user-name lookups (REPL completion, history file), which
# needs the glibc the binary was built with: the same Debian release, as for any local build.
# The price: the first exception a static binary throws sorts its unwind tables (about 10 ms;
# `culture solve` throws none on its way, --help and parse errors do). The sanitizers need the
# shared runtimes; a library found only shared (cmake/archives.cmake)
# leaves the C++ runtime static only.
if(NOT CULTURE_SANITIZE AND NOT CULTURE_TSAN AND NOT CULTURE_FUZZ
   AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  get_property(culture_shared_only GLOBAL PROPERTY CULTURE_SHARED_ONLY)
  if(culture_shared_only)
    target_link_options(culture PRIVATE -static-libstdc++ -static-libgcc)
  else()
    target_link_options(culture PRIVATE -static)
  endif()
endif()
# The compiler's subcommands (check, build, dump, export).
target_link_libraries(culture PRIVATE culture_compiler culture_export)
# `culture play` and `culture repl`: dialogues explained, and the REPL engine (runtime libraries).
target_sources(culture PRIVATE cmd_play.cpp cmd_repl.cpp)
target_link_libraries(culture PRIVATE culture_repl culture_agents culture_explain culture_dialogue)
# Results stores of studies: export-results, merge, report (dispatch on the study kind).
target_sources(culture PRIVATE cmd_results.cpp report_kinds.cpp)
target_link_libraries(culture PRIVATE culture_results)
# `culture sim`: the boat simulator.
target_sources(culture PRIVATE cmd_sim.cpp)
target_link_libraries(culture PRIVATE culture_sim)
# Fairness studies: culture study (random, culture, tournament) and their report kinds.
target_sources(culture PRIVATE cmd_study.cpp)
target_link_libraries(culture PRIVATE culture_study)
# `culture lsp`: the language server for editors.
target_sources(culture PRIVATE cmd_lsp.cpp)
target_link_libraries(culture PRIVATE culture_lsp)
