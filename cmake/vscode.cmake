# The VS Code extension as a .vsix (compiler/lsp/vscode), built with npm from its lockfile and
# @vscode/vsce, installed as share/culture/vscode/culture-language.vsix. It needs npm and the npm
# registry, and takes about a minute, so it is not part of `all`: `make package` builds the
# target vsix before cpack; installing without it leaves the extension out.
find_program(CULTURE_NPM npm)
find_program(CULTURE_NPX npx)
if(NOT CULTURE_NPM OR NOT CULTURE_NPX)
  return()
endif()
set(vscode_source ${CMAKE_SOURCE_DIR}/compiler/lsp/vscode)
set(vscode_stage ${CMAKE_BINARY_DIR}/vscode/extension)
set(vscode_files package.json package-lock.json .vscodeignore README.md extension.js
  language-configuration.json syntaxes/culture.tmLanguage.json)
set(vscode_inputs)
foreach(f ${vscode_files})
  list(APPEND vscode_inputs ${vscode_source}/${f})
endforeach()
set(CULTURE_VSIX_FILE ${CMAKE_BINARY_DIR}/vscode/culture-language.vsix)
# Staged in the build tree (the source tree gets no node_modules); the licence is the repo's.
# The project has no public repository address yet, hence --allow-missing-repository: put it in
# package.json's "repository" when it has one.
add_custom_command(OUTPUT ${CULTURE_VSIX_FILE}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${vscode_stage}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${vscode_stage}/syntaxes
  COMMAND ${CMAKE_COMMAND} -E copy ${vscode_inputs} ${vscode_stage}
  COMMAND ${CMAKE_COMMAND} -E copy ${vscode_source}/syntaxes/culture.tmLanguage.json
          ${vscode_stage}/syntaxes/
  COMMAND ${CMAKE_COMMAND} -E rm ${vscode_stage}/culture.tmLanguage.json
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/LICENSE ${vscode_stage}/LICENSE
  COMMAND ${CMAKE_COMMAND} -E chdir ${vscode_stage}
          ${CULTURE_NPM} ci --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E chdir ${vscode_stage}
          ${CULTURE_NPX} --no-install vsce package --allow-missing-repository
          -o ${CULTURE_VSIX_FILE}
  DEPENDS ${vscode_inputs} ${CMAKE_SOURCE_DIR}/LICENSE
  COMMENT "Packaging the VS Code extension (npm ci, vsce package)"
  VERBATIM)
add_custom_target(vsix DEPENDS ${CULTURE_VSIX_FILE})
install(FILES ${CULTURE_VSIX_FILE} DESTINATION share/culture/vscode OPTIONAL)
