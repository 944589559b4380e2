# End-to-end tests of `culture study` / report / export-results / merge (seconds each).
add_test(NAME study_cli
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/study_cli.sh $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR})
add_test(NAME study_resume_kill
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/study_resume.sh $<TARGET_FILE:culture>)
find_program(CULTURE_MPIRUN mpirun)
if(CULTURE_HAVE_MPI AND CULTURE_MPIRUN)
  add_test(NAME study_mpi
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/study_mpi.sh $<TARGET_FILE:culture>)
  if(CULTURE_SANITIZE)
    # OpenMPI's runtime leaks its own start-up allocations, from components it dlcloses before
    # exit (so no suppression can name them). Our study code's leaks are checked by study_cli
    # and study_resume_kill, which run the same engine without MPI; here ASan still checks memory
    # errors and UBSan undefined behaviour.
    set_tests_properties(study_mpi PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()
add_test(NAME study_store_damage
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store_damage.sh $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR})
# About 200 commands on damaged copies of a store: a minute on a loaded machine.
set_tests_properties(study_store_damage PROPERTIES LABELS slow)
# Hostile file names (newline, HTML, Markdown) in the terminal lines and summary.md.
add_test(NAME study_escaping
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/escaping.sh $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR})
# The reports' headlines against the store (and a study of the edited culture), seconds.
add_test(NAME study_headline
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/headline.sh $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR})
# The runner's pool with several threads, the digest of one thread (also under ThreadSanitizer:
# label `threaded`, built by the target threaded_tests).
foreach(kind random boat)
  add_test(NAME study_threaded_${kind} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/threaded.sh
    $<TARGET_FILE:culture> ${CMAKE_SOURCE_DIR} ${kind})
  set_tests_properties(study_threaded_${kind} PROPERTIES LABELS threaded)
endforeach()
