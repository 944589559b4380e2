# culture_random: the project's PRNG (header-only rng.h) and random cultures and agents as the
# paper's authors generated them.
add_library(culture_random
  src/random_culture.cpp
)
target_include_directories(culture_random PUBLIC include)
target_link_libraries(culture_random PUBLIC culture_model PRIVATE culture_warnings)
