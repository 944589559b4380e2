# Unit tests of the boat simulator: vessel model, field, Frechet distance, runs and trials on the
# example cultures (compiled here, so the test links the compiler; culture_sim itself does not).
add_executable(sim_tests
  main.cpp
  boat_test.cpp
  frechet_test.cpp
  trial_test.cpp
  hand_checked_test.cpp
  model_test.cpp
  scenario_test.cpp
  encounter_test.cpp
  kernel_test.cpp
)
target_link_libraries(sim_tests PRIVATE culture_sim culture_sim_study culture_study_gather culture_compiler culture_fmt doctest::doctest
  culture_warnings)
target_compile_definitions(sim_tests PRIVATE CULTURE_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples"
  CULTURE_SCENARIOS_DIR="${CMAKE_SOURCE_DIR}/sim/scenarios")
add_test(NAME sim_unit COMMAND sim_tests)
