# Conformance of the argumentation engine against the shared data set (µ-toksia's DS-PR answers
# and brute force). Registered only where the data is present (CI has it at ../shared).
add_executable(conformance_argu conformance_argu.cpp)
target_link_libraries(conformance_argu PRIVATE culture_argu fmt::fmt culture_warnings)
set(CULTURE_CONFORMANCE_DIR "${CMAKE_SOURCE_DIR}/../shared/conformance")
if(EXISTS "${CULTURE_CONFORMANCE_DIR}/ds-pr/answers.tsv")
  add_test(NAME conformance_argu COMMAND conformance_argu "${CULTURE_CONFORMANCE_DIR}")
  # A few minutes of CPU (the dense 100-argument frameworks need the exact search for nearly
  # every query, with witnesses checked): slow, so the sanitizer run skips it.
  set_tests_properties(conformance_argu PROPERTIES LABELS slow TIMEOUT 3000)
endif()

# `culture solve` end to end: ICCMA interface and malformed files.
add_test(NAME solve_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/solve_cli.sh $<TARGET_FILE:culture>)
