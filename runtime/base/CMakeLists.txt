# culture_base: header-only foundations shared by every runtime library: the project's one
# pseudo-random generator (rng.h) and its one bitset (bitset.h: word views and an owning Bitset).
add_library(culture_base INTERFACE)
target_include_directories(culture_base INTERFACE include)
