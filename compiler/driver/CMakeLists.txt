# The `culture` driver binary. Each subcommand is one cmd_<name>.cpp file; list it here and in
# command_list.def.
add_executable(culture
  main.cpp
)
target_include_directories(culture PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(culture PRIVATE culture_model CLI11::CLI11 fmt::fmt culture_warnings)
set_target_properties(culture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
