# culture_vm: the verifier bytecode interpreter (three-valued and full-information) and the
# per-pair verifier bitsets of the fast dialogue path.
add_library(culture_vm
  src/machine.cpp
  src/verdicts.cpp
)
target_include_directories(culture_vm PUBLIC include)
target_link_libraries(culture_vm PUBLIC culture_model culture_base PRIVATE culture_warnings)
