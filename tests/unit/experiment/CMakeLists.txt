# The experiment context, single-threaded and with several threads (label `threaded`: these also
# run under ThreadSanitizer, `make test-tsan`).
add_executable(experiment_tests
  main.cpp
  experiment_test.cpp
)
target_link_libraries(experiment_tests PRIVATE culture_experiment culture_agents culture_random
  doctest::doctest culture_warnings)
find_package(Threads REQUIRED)
target_link_libraries(experiment_tests PRIVATE Threads::Threads)
add_test(NAME experiment_threaded COMMAND experiment_tests)
set_tests_properties(experiment_threaded PROPERTIES LABELS threaded)
# Everything labelled `threaded`, so that a ThreadSanitizer build compiles only what it runs:
# these tests and the culture binary (tests/study: study_threaded_random, study_threaded_boat).
add_custom_target(threaded_tests DEPENDS experiment_tests culture)
