# Conformance of the argumentation engine against the shared data set (µ-toksia's DS-PR answers
# and brute force). Registered only where the data is present (CI has it at ../shared).
add_executable(conformance_argu conformance_argu.cpp)
target_link_libraries(conformance_argu PRIVATE culture_argu fmt::fmt culture_warnings)
set(CULTURE_CONFORMANCE_DIR "${CMAKE_SOURCE_DIR}/../shared/conformance")
if(EXISTS "${CULTURE_CONFORMANCE_DIR}/ds-pr/answers.tsv")
  add_test(NAME conformance_argu COMMAND conformance_argu "${CULTURE_CONFORMANCE_DIR}")
endif()
