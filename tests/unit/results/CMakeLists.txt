# Unit tests of the results store (create, resume, refuse, merge, digest, disk full) and the
# statistics.
add_executable(results_tests store_test.cpp stats_test.cpp)
target_link_libraries(results_tests PRIVATE culture_results doctest::doctest culture_warnings)
add_test(NAME results_unit COMMAND results_tests)
