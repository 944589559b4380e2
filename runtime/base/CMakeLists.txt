# culture_base: header-only foundations shared by every runtime library: the project's one
# pseudo-random generator (rng.h) and its one bitset (bitset.h: word views and an owning Bitset),
# "did you mean" (suggest.h) and where the executable's data is (resources.h).
add_library(culture_base INTERFACE)
target_include_directories(culture_base INTERFACE include)
