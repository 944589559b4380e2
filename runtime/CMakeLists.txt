# Runtime libraries. None of them links the compiler.
add_subdirectory(base)
add_subdirectory(io)
add_subdirectory(model)
add_subdirectory(vm)
add_subdirectory(explain)
add_subdirectory(argu)
add_subdirectory(agents)
add_subdirectory(dialogue)
add_subdirectory(experiment)
# Not in the WebAssembly build (cmake/wasm.cmake): SQLite, threads and MPI, libedit.
if(NOT CULTURE_WASM)
  add_subdirectory(random) # random cultures: for studies
  add_subdirectory(results)
  add_subdirectory(study)
  add_subdirectory(repl)
endif()
