# Installation in the GNU layout, and the build tree laid out the same way.
#
#   PREFIX/bin/culture, culture-mpi
#   PREFIX/share/culture/{stdlib,plots,examples,scenarios}  found at run time as ../share/culture
#   PREFIX/share/man/man1/culture*.1                   made by `culture completion man`
#   PREFIX/share/bash-completion/completions/culture   made by `culture completion bash`
#   PREFIX/share/culture/vscode/culture-language.vsix  (cmake/vscode.cmake, `make package`)
#   PREFIX/share/doc/culture/{LICENSE,CITATION.cff,README.md}
#
# The executable finds share/culture beside it (runtime/base/include/culture/base/resources.h),
# so the folder names below are fixed, not GNUInstallDirs variables: a different datadir would
# not be found.

set(CULTURE_DATA_DIRS
  stdlib   ${CMAKE_SOURCE_DIR}/stdlib
  plots    ${CMAKE_SOURCE_DIR}/runtime/results/plots
  examples ${CMAKE_SOURCE_DIR}/examples
  scenarios ${CMAKE_SOURCE_DIR}/sim/scenarios)

# The build tree: build/share/culture/NAME links to the source folder, so build/culture (and
# the test binaries below build/) find the data as an installed culture does, and edits to the
# stdlib or the plotting scripts need no rebuild.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/culture)
set(rest ${CULTURE_DATA_DIRS})
while(rest)
  list(POP_FRONT rest name source)
  file(CREATE_LINK ${source} ${CMAKE_BINARY_DIR}/share/culture/${name} SYMBOLIC)
  install(DIRECTORY ${source}/ DESTINATION share/culture/${name}
    PATTERN __pycache__ EXCLUDE PATTERN "*.pyc" EXCLUDE)
endwhile()

install(TARGETS culture RUNTIME DESTINATION bin)
if(TARGET culture-mpi)
  install(TARGETS culture-mpi RUNTIME DESTINATION bin)
endif()
# The manual pages and the completion script come from the driver's own option tree, so they
# are remade whenever the driver is relinked (a few milliseconds).
set(CULTURE_MAN_DIR ${CMAKE_BINARY_DIR}/man/man1)
set(CULTURE_COMPLETION ${CMAKE_BINARY_DIR}/completion/culture)
add_custom_command(OUTPUT ${CULTURE_MAN_DIR}/culture.1 ${CULTURE_COMPLETION}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${CULTURE_MAN_DIR}
  COMMAND $<TARGET_FILE:culture> completion man ${CULTURE_MAN_DIR}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/completion
  COMMAND sh -c "$0 completion bash > $1" $<TARGET_FILE:culture> ${CULTURE_COMPLETION}
  DEPENDS culture
  COMMENT "Manual pages and bash completion from culture's options"
  VERBATIM)
add_custom_target(manpages ALL DEPENDS ${CULTURE_MAN_DIR}/culture.1 ${CULTURE_COMPLETION})
install(DIRECTORY ${CULTURE_MAN_DIR}/ DESTINATION share/man/man1)
install(FILES ${CULTURE_COMPLETION} DESTINATION share/bash-completion/completions)

install(FILES ${CMAKE_SOURCE_DIR}/LICENSE ${CMAKE_SOURCE_DIR}/CITATION.cff
  ${CMAKE_SOURCE_DIR}/README.md DESTINATION share/doc/culture)
include(${CMAKE_CURRENT_LIST_DIR}/vscode.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/package.cmake)
