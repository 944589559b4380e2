# The `culture` driver. Each subcommand is one cmd_<name>.cpp file; list it here and in
# command_list.def. The sources build once, as culture_driver's objects, for two executables:
# `culture`, and `culture-mpi` where OpenMPI is found. They differ only in where a study's units
# go (runtime/study/CMakeLists.txt): libmpi is shared only, and loading it costs every process
# about 7 ms, so `culture` leaves it out and execs `culture-mpi` for `culture study --mpi`.
add_library(culture_driver OBJECT
  main.cpp
  load_culture.cpp
  cmd_check.cpp
  cmd_build.cpp
  cmd_dump.cpp
  cmd_export.cpp
  cmd_solve.cpp
)
target_include_directories(culture_driver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(culture_driver PUBLIC culture_model culture_argu culture_io culture_version
  CLI11::CLI11 culture_fmt culture_warnings)
# The compiler's subcommands (check, build, dump, export).
target_link_libraries(culture_driver PUBLIC culture_compiler culture_export)
# `culture play` and `culture repl`: dialogues explained, and the REPL engine (runtime libraries).
target_sources(culture_driver PRIVATE cmd_play.cpp cmd_repl.cpp)
target_link_libraries(culture_driver PUBLIC culture_repl culture_agents culture_explain culture_dialogue)
# Results stores of studies: export-results, merge, report (each kind's report through the
# dispatch it shares with the Python module: culture/sim/report_kinds.h).
target_sources(culture_driver PRIVATE cmd_results.cpp report_kinds.cpp)
target_link_libraries(culture_driver PUBLIC culture_results)
# `culture sim`: the boat simulator.
target_sources(culture_driver PRIVATE cmd_sim.cpp)
target_link_libraries(culture_driver PUBLIC culture_sim culture_sim_views culture_sim_study)
# Fairness studies: culture study (random, culture, tournament) and their report kinds.
target_sources(culture_driver PRIVATE cmd_study.cpp)
target_link_libraries(culture_driver PUBLIC culture_study)
# `culture test`: a culture's expectations evaluated.
target_sources(culture_driver PRIVATE cmd_test.cpp)
# `culture table`: omega of every ordered pair, with its witness.
target_sources(culture_driver PRIVATE cmd_table.cpp)
target_link_libraries(culture_driver PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(culture_driver PUBLIC culture_expect)
# `culture lsp`: the language server for editors.
target_sources(culture_driver PRIVATE cmd_lsp.cpp)
target_link_libraries(culture_driver PUBLIC culture_lsp)
# `culture completion`: bash completion and man pages from the options above; "did you mean".
target_sources(culture_driver PRIVATE cmd_completion.cpp)
target_link_libraries(culture_driver PUBLIC culture_base)
# `culture serve`: JSON requests and answers, one per line, the culture kept loaded (SERVE.md).
target_sources(culture_driver PRIVATE cmd_serve.cpp)
target_link_libraries(culture_driver PUBLIC culture_serve)

add_executable(culture)
target_link_libraries(culture PRIVATE culture_driver culture_study_gather)
set_target_properties(culture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# Start-up is most of a one-query `culture solve`, so the driver is linked fully static: no
# dynamic loader, no relocations, fewer pages faulted in (perf stat, one dense 100-argument
# DS-PR query: 11 ms of CPU static, 15 ms as a PIE with libc shared). glibc's static libc still
# loads its NSS modules for libedit's user-name lookups (REPL completion, history file), which
# needs the glibc the binary was built with: the same Debian release, as for any local build.
# The price: the first exception a static binary throws sorts its unwind tables (about 10 ms;
# `culture solve` throws none on its way, --help and parse errors do). The sanitizers need the
# shared runtimes; a library found only shared (cmake/archives.cmake) leaves the C++
# runtime static only.
if(NOT CULTURE_SANITIZE AND NOT CULTURE_TSAN AND NOT CULTURE_FUZZ
   AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  get_property(culture_shared_only GLOBAL PROPERTY CULTURE_SHARED_ONLY)
  if(culture_shared_only)
    target_link_options(culture PRIVATE -static-libstdc++ -static-libgcc)
  else()
    target_link_options(culture PRIVATE -static)
  endif()
endif()

if(CULTURE_HAVE_MPI)
  add_executable(culture-mpi)
  target_link_libraries(culture-mpi PRIVATE culture_driver culture_study_gather_mpi)
  set_target_properties(culture-mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_dependencies(culture culture-mpi) # built together: `culture study --mpi` execs it
endif()
