# The playground (README "Playground"): the compiler and runtime as one WebAssembly module
# (culture_wasm.js, the .wasm inlined by SINGLE_FILE), and the page build/playground.html that
# inlines it (page/, bundled with esbuild from npm; see page/build.sh).
add_executable(culture_wasm wasm_main.cpp)
target_link_libraries(culture_wasm PRIVATE culture_serve culture_warnings)
set_target_properties(culture_wasm PROPERTIES SUFFIX ".js" RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# MODULARIZE: a factory (createCulture) the page and its Web Worker call; SINGLE_FILE: the
# .wasm inside the .js as base64, so the page is one file; the stdlib embedded where the
# compiler looks for it (wasm_main.cpp). No network: ENVIRONMENT without fetch of the module.
target_link_options(culture_wasm PRIVATE
  -sMODULARIZE=1 -sEXPORT_NAME=createCulture -sSINGLE_FILE=1 -sALLOW_MEMORY_GROWTH=1
  -sENVIRONMENT=web,worker,node -sEXPORTED_FUNCTIONS=_culture_request,_main
  "-sEXPORTED_RUNTIME_METHODS=['ccall','cwrap']" -sINVOKE_RUN=0
  --embed-file ${CMAKE_SOURCE_DIR}/stdlib@/share/culture/stdlib)
set_property(TARGET culture_wasm APPEND PROPERTY LINK_DEPENDS ${CMAKE_SOURCE_DIR}/stdlib)

# The page: one HTML file, everything inlined (page/build.mjs).
file(GLOB culture_page_inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/src/*.js
  ${CMAKE_SOURCE_DIR}/examples/*.culture ${CMAKE_SOURCE_DIR}/stdlib/*/*.culture)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/playground.html
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/page/build.sh ${CMAKE_CURRENT_SOURCE_DIR}/page
    ${CMAKE_BINARY_DIR}/playground-page ${CMAKE_SOURCE_DIR} $<TARGET_FILE:culture_wasm>
    ${CMAKE_BINARY_DIR}/playground.html
  DEPENDS culture_wasm ${culture_page_inputs} page/build.sh page/build.mjs page/template.html
    page/style.css page/package.json page/package-lock.json
  COMMENT "Building the playground page (playground.html)"
  VERBATIM)
add_custom_target(playground ALL DEPENDS ${CMAKE_BINARY_DIR}/playground.html)
