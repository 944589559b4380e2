# Unit tests (doctest), golden tests, conformance tests, fuzz targets and benchmarks.
add_subdirectory(golden)
add_subdirectory(bench)
if(CULTURE_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(unit/argu)
add_subdirectory(unit/runtime)
add_subdirectory(conformance)
