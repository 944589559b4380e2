# The speedboat simulator of the paper's section 6, in three targets, each above the one before
# (README "Architecture"; tests/layering checks it):
#   culture_sim        the library: vessel model, controller, potential fields, scenario, world
#                      and runs, trial metrics, Frechet distances, the model's identity (params),
#                      and the adapter from a culture to the pairs' verdicts (negotiate.cpp, the
#                      only file that knows of cultures; its dialogues go through the runtime's
#                      experiment API). Links the runtime, never the compiler, the REPL or the
#                      study runner; starts no thread.
#   culture_sim_views  one trial shown: its trajectories as SVG, its HTML replay.
#   culture_sim_study  the boat study, a kind on the one study runner (runtime/study), and its
#                      report; the dispatch of every kind's report (report_kinds.h: the one
#                      library that links both the fairness studies and the boat study).
find_package(Eigen3 REQUIRED NO_MODULE)
# Scenario files are TOML: Debian's libtomlplusplus-dev, used header-only (scenario_file.cpp
# defines TOML_HEADER_ONLY) because the culture binary links statically and Debian ships toml++
# as a shared library only.
find_path(TOMLPLUSPLUS_INCLUDE_DIR toml++/toml.h REQUIRED
  DOC "toml++ headers (Debian: libtomlplusplus-dev; .ci/install-deps installs it)")

add_library(culture_sim
  src/boat.cpp
  src/controller.cpp
  src/field.cpp
  src/scenario.cpp
  src/scenario_file.cpp
  src/obstacle.cpp
  src/encounter.cpp
  src/trajectories.cpp
  src/run.cpp
  src/frechet.cpp
  src/trial.cpp
  src/negotiate.cpp
  src/params.cpp
)
target_include_directories(culture_sim PUBLIC include)
target_include_directories(culture_sim SYSTEM PRIVATE ${TOMLPLUSPLUS_INCLUDE_DIR})
# The step's kernels (kernel.h, inline, so compiled where they are used: hence PUBLIC) are plain
# arithmetic, and no build may fuse a multiply and an add (as -march=native with FMA could): that
# would change the pinned results (model_test) from one build to another.
target_compile_options(culture_sim PUBLIC -ffp-contract=off)
# run.cpp's wide path (AVX2, chosen at run time) instantiates the kernels on 256-bit vectors
# outside an AVX function too: GCC then warns that passing them by value has another ABI without
# AVX. Every such call is inlined into the AVX2 function (flatten), so no call crosses the ABIs.
set_source_files_properties(src/run.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)
target_link_libraries(culture_sim PUBLIC Eigen3::Eigen culture_experiment culture_model
  culture_dialogue culture_vm culture_explain culture_base
  PRIVATE culture_agents culture_io culture_fmt culture_warnings)

# The replay page is written as a plain HTML file and compiled in as one string.
set(CULTURE_REPLAY_PAGE ${CMAKE_CURRENT_SOURCE_DIR}/replay/replay.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CULTURE_REPLAY_PAGE})
file(READ ${CULTURE_REPLAY_PAGE} CULTURE_REPLAY_HTML)
configure_file(src/replay_template.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/replay_template.cpp @ONLY)
add_library(culture_sim_views src/svg.cpp src/replay.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/replay_template.cpp)
target_link_libraries(culture_sim_views PUBLIC culture_sim
  PRIVATE culture_fmt nlohmann_json::nlohmann_json culture_warnings)

add_library(culture_sim_study src/study.cpp src/report.cpp src/report_kinds.cpp)
target_link_libraries(culture_sim_study PUBLIC culture_sim culture_study culture_results
  PRIVATE culture_fmt culture_warnings)
