# Unit tests of the results store (create, resume, refuse, merge, digest, disk full), the
# statistics, and the fault injection of fault_test.cpp (a VFS shim failing the k-th write, sync
# or read around commit, merge and create: its own test, about 3 s of CPU).
add_executable(results_tests store_test.cpp stats_test.cpp fault_test.cpp)
target_link_libraries(results_tests PRIVATE culture_results doctest::doctest culture_warnings)
add_test(NAME results_unit COMMAND results_tests --test-case-exclude=*k-th*)
add_test(NAME results_faults COMMAND results_tests --test-case=*k-th*)
