# Runtime libraries. None of them links the compiler.
add_subdirectory(model)
