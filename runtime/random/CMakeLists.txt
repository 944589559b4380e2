# culture_random: random cultures as the paper's authors generated them.
add_library(culture_random
  src/random_culture.cpp
)
target_include_directories(culture_random PUBLIC include)
target_link_libraries(culture_random PUBLIC culture_model culture_base PRIVATE culture_warnings)
