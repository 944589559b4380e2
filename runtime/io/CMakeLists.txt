# culture_io: bounded whole-file reads and atomic writes, the only way the toolchain touches files.
add_library(culture_io src/read.cpp src/write.cpp)
target_include_directories(culture_io PUBLIC include)
target_link_libraries(culture_io PRIVATE culture_fmt culture_warnings)
