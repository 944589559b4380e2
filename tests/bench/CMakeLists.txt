# bench_compile: compile time of boat.culture and a generated 10,000-argument culture
# (tests/bench/run_compile.sh runs it; gen_culture.py writes the large input).
if(TARGET culture_compiler)
  add_executable(bench_compile bench_compile.cpp)
  target_link_libraries(bench_compile PRIVATE culture_compiler culture_warnings)
endif()

# bench_dialogue: dialogues per second on random 50-argument cultures (play and budget sweep)
# and the strategy comparison (conceded share, objective loss) over budgets 0..60.
add_executable(bench_dialogue bench_dialogue.cpp)
target_link_libraries(bench_dialogue PRIVATE culture_experiment culture_agents culture_random
  culture_warnings)

# bench_argu: the argumentation engine on the experiments' workload, the conformance frameworks
# and an ICCMA-size framework (medians; run from the repository root).
add_executable(bench_argu bench_argu.cpp)
target_link_libraries(bench_argu PRIVATE culture_argu culture_experiment culture_agents
  culture_random culture_fmt
  culture_warnings)

# bench_sim: one boat-simulator trial by phase (dialogues, physics, Frechet), one core.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE culture_sim culture_compiler culture_fmt culture_warnings)

# resources.py: time and peak RSS of check, build, play and repl on generated 10,000- and
# 50,000-argument cultures (README "Resources"). ctest only smoke-runs it on 200 arguments: every
# command must succeed and write its output; no figure is checked.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME bench/resources_smoke
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/resources.py
    --culture $<TARGET_FILE:culture> --sizes 200)
set_tests_properties(bench/resources_smoke PROPERTIES LABELS bench TIMEOUT 300)
