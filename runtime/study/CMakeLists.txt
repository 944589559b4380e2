# culture_study: fairness studies (random cultures, a culture's audit, tournaments) on the
# experiment context, written to the results store; their reports. MPI is optional: found,
# it enables `culture study ... --mpi`.
#
# Where a study's units go (src/gather.cpp) comes in two variants, object libraries that an
# executable links exactly one of: culture_study_gather (this process writes the store) and
# culture_study_gather_mpi (ranks send units to rank 0). Only `culture-mpi` links the second:
# loading libmpi costs every process about 7 ms at start, a one-query `culture solve` included,
# so the fully static `culture` execs `culture-mpi` when it is asked for --mpi.
add_library(culture_study
  src/options.cpp
  src/pool.cpp
  src/engine.cpp
  src/progress.cpp
  src/runner.cpp
  src/report_common.cpp
  src/report_random.cpp
  src/report_culture.cpp
  src/cost_cut.cpp
  src/report_tournament.cpp
)
target_include_directories(culture_study PUBLIC include PRIVATE src)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
culture_prefer_archives(CULTURE_XXHASH PkgConfig::XXHASH xxhash) # static: cmake/archives.cmake
find_package(Threads REQUIRED)
target_link_libraries(culture_study PUBLIC culture_results culture_random culture_model
  PRIVATE culture_experiment culture_agents culture_dialogue ${CULTURE_XXHASH} Threads::Threads
  culture_fmt culture_warnings)
target_compile_options(culture_study PRIVATE -mpopcnt)

function(culture_study_gather_variant name)
  add_library(${name} OBJECT src/gather.cpp)
  target_include_directories(${name} PRIVATE src)
  target_link_libraries(${name} PUBLIC culture_study PRIVATE culture_warnings)
endfunction()
culture_study_gather_variant(culture_study_gather)

option(CULTURE_MPI "Build `culture-mpi`, for `culture study --mpi`, when OpenMPI is found" ON)
if(CULTURE_MPI)
  find_package(MPI COMPONENTS CXX QUIET) # the C API, found through the CXX component (no C language here)
endif()
if(MPI_CXX_FOUND)
  culture_study_gather_variant(culture_study_gather_mpi)
  target_link_libraries(culture_study_gather_mpi PUBLIC MPI::MPI_CXX)
  target_compile_definitions(culture_study_gather_mpi PRIVATE CULTURE_HAVE_MPI=1 OMPI_SKIP_MPICXX=1)
  set(CULTURE_HAVE_MPI ON CACHE INTERNAL "")
  message(STATUS "culture study: MPI found (${MPI_CXX_LIBRARIES}): building culture-mpi")
else()
  set(CULTURE_HAVE_MPI OFF CACHE INTERNAL "")
  message(STATUS "culture study: MPI not found, --mpi disabled")
endif()
