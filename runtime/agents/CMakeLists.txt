# culture_agents: agents and populations. Agent descriptions written by people (inline specs,
# JSON files), the one population drawer and the seeding rule of random agents. Used by
# `culture play`, the REPL, the benchmarks, the study and the simulator; needs no terminal.
add_library(culture_agents
  src/agent_json.cpp
  src/agent_spec.cpp
  src/population.cpp
)
target_include_directories(culture_agents PUBLIC include)
target_link_libraries(culture_agents PUBLIC culture_model culture_base culture_explain
  PRIVATE culture_vm culture_io nlohmann_json::nlohmann_json culture_fmt culture_warnings)
