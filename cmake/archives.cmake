# Start-up is most of a one-query `culture solve`, and every shared library a process loads costs
# it mapping and symbol relocation (measured: the driver's seven shared C/C++ dependencies took
# about 6 ms of a 13 ms `culture --version`; libfmt.so alone brings in libstdc++.so and its
# thousands of relocations). So fmt's compiled part is built here into the static culture_fmt
# (cmake/fmt_compiled.cpp; Debian ships no libfmt.a), which every target links instead of
# fmt::fmt, and the small C libraries are linked from the static archives Debian ships.
#
# A shared object cannot take them: Debian builds several (libsqlite3.a, libedit.a, libtinfo.a,
# the ANTLR runtime) without -fPIC. A target that is one (the Python module, python/) sets its
# property CULTURE_LINK_SHARED, and every library it links then brings in the shared libraries
# instead: the choice is a generator expression evaluated for the target being linked.
set(culture_link_shared "$<BOOL:$<TARGET_PROPERTY:CULTURE_LINK_SHARED>>")

# culture_prefer_archives(OUT FALLBACK name...): OUT is the list of lib<name>.a archives when all
# are found (FALLBACK, the shared imported target, for a CULTURE_LINK_SHARED target), else
# FALLBACK, and the global property CULTURE_SHARED_ONLY names it (the driver is then not linked
# fully static).
function(culture_prefer_archives out fallback)
  set(paths "")
  foreach(name IN LISTS ARGN)
    find_library(CULTURE_ARCHIVE_${name} NAMES lib${name}.a)
    if(NOT CULTURE_ARCHIVE_${name})
      message(STATUS "lib${name}.a not found: linking ${fallback} shared")
      set_property(GLOBAL APPEND PROPERTY CULTURE_SHARED_ONLY ${fallback})
      set(${out} ${fallback} PARENT_SCOPE)
      return()
    endif()
    list(APPEND paths "$<$<NOT:${culture_link_shared}>:${CULTURE_ARCHIVE_${name}}>")
  endforeach()
  list(APPEND paths "$<${culture_link_shared}:${fallback}>")
  set(${out} ${paths} PARENT_SCOPE)
endfunction()

# fmt as a static library. Consumers compile exactly as against Debian's libfmt.so (fmt::fmt's
# include directory and FMT_SHARED, which on GCC and Clang only makes FMT_API default-visible),
# so the switch changed no object file.
add_library(culture_fmt STATIC ${CMAKE_CURRENT_LIST_DIR}/fmt_compiled.cpp)
target_include_directories(culture_fmt PUBLIC
  $<TARGET_PROPERTY:fmt::fmt,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(culture_fmt PUBLIC FMT_SHARED)
