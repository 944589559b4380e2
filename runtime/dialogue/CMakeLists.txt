# culture_dialogue: agents, knowledge, privacy accounting, the dialogue engine (knowledge-based
# and fast), strategies, and the outcome and fairness of a dispute.
add_library(culture_dialogue
  src/tables.cpp
  src/knowledge.cpp
  src/player.cpp
  src/outcome.cpp
  src/ranking_strategy.cpp
  src/builtin_strategies.cpp
  src/strategy_registry.cpp
  src/dialogue.cpp
  src/fast.cpp
  src/objective.cpp
)
target_include_directories(culture_dialogue PUBLIC include)
# culture_argu is public: framework_of (framework.h) returns an argu::Framework.
target_link_libraries(culture_dialogue PUBLIC culture_vm culture_base culture_argu
  PRIVATE culture_warnings)

# The fast path counts bits in its inner loop; without POPCNT, std::popcount is a libgcc call.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mpopcnt CULTURE_HAS_MPOPCNT)
if(CULTURE_HAS_MPOPCNT AND NOT CULTURE_WASM) # WebAssembly has its popcnt instruction
  target_compile_options(culture_dialogue PRIVATE -mpopcnt)
endif()
