# culture_repl: the REPL engine (commands over a loaded model::Culture), its terminal front end
# (libedit) and the agent descriptions shared with `culture play`. Never links the compiler.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)

add_library(culture_repl
  src/agent_json.cpp
  src/agent_spec.cpp
  src/command_table.cpp
  src/commands_accept.cpp
  src/commands_agents.cpp
  src/commands_culture.cpp
  src/commands_dialogue.cpp
  src/commands_verify.cpp
  src/line_editor.cpp
  src/population.cpp
  src/run.cpp
  src/session.cpp
  src/session_state.cpp
  src/tokenize.cpp
  src/transcript.cpp
)
target_include_directories(culture_repl PUBLIC include PRIVATE src)
target_link_libraries(culture_repl
  PUBLIC culture_model culture_explain culture_dialogue culture_vm
  PRIVATE culture_argu nlohmann_json::nlohmann_json fmt::fmt PkgConfig::LIBEDIT culture_warnings)
