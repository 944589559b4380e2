# Conformance of the argumentation engine against the data set in data/ (µ-toksia's DS-PR answers
# and brute force). Always registered: a missing or empty data set fails the test.
add_executable(conformance_argu conformance_argu.cpp)
target_link_libraries(conformance_argu PRIVATE culture_argu culture_fmt culture_warnings)
add_test(NAME conformance_argu COMMAND conformance_argu "${CMAKE_CURRENT_SOURCE_DIR}/data")
set_tests_properties(conformance_argu PROPERTIES LABELS slow TIMEOUT 3000)

# `culture solve` end to end: ICCMA interface and malformed files.
add_test(NAME solve_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/solve_cli.sh $<TARGET_FILE:culture>
  ${PROJECT_VERSION})
