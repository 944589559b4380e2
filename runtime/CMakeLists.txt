# Runtime libraries. None of them links the compiler.
add_subdirectory(model)
add_subdirectory(vm)
add_subdirectory(explain)
add_subdirectory(argu)
add_subdirectory(random)
add_subdirectory(results)
add_subdirectory(dialogue)
add_subdirectory(repl)
