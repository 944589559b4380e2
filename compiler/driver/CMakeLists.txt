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
target_link_libraries(culture PRIVATE culture_model culture_argu culture_version CLI11::CLI11
  fmt::fmt culture_warnings)
set_target_properties(culture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# Start-up is most of a one-query `culture solve`: the C++ runtime linked in saves the dynamic
# loader its symbol lookups (the sanitizers need the shared one).
if(NOT CULTURE_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_link_options(culture PRIVATE -static-libstdc++ -static-libgcc)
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
