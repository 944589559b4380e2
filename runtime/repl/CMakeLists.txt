# culture_repl: the REPL engine (commands over a loaded model::Culture), its terminal front end
# (libedit). Agents come from culture_agents. Never links the compiler.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)
# libedit with its own dependencies (termcap from libtinfo, libbsd, libmd), static when present.
culture_prefer_archives(CULTURE_LIBEDIT PkgConfig::LIBEDIT edit tinfo bsd md)

add_library(culture_repl
  src/command_table.cpp
  src/commands_accept.cpp
  src/commands_agents.cpp
  src/commands_culture.cpp
  src/commands_dialogue.cpp
  src/commands_verify.cpp
  src/line_editor.cpp
  src/run.cpp
  src/session.cpp
  src/session_state.cpp
  src/tokenize.cpp
)
target_include_directories(culture_repl PUBLIC include PRIVATE src)
target_link_libraries(culture_repl
  PUBLIC culture_model culture_agents culture_explain culture_dialogue culture_vm
  PRIVATE culture_argu nlohmann_json::nlohmann_json culture_fmt ${CULTURE_LIBEDIT} culture_warnings)
target_include_directories(culture_repl SYSTEM PRIVATE ${LIBEDIT_INCLUDE_DIRS})
