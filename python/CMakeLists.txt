# `import culture`: the compiled extension culture._culture (pybind11) and the pure-Python package
# around it. The build tree's python/ folder is an importable copy of the package
# (PYTHONPATH=build/python); pip installs the same files (pyproject.toml drives this build).
pybind11_add_module(_culture MODULE NO_EXTRAS
  src/module.cpp
  src/compile.cpp
  src/culture.cpp
  src/play.cpp
  src/solve.cpp
  src/results.cpp
  src/study.cpp
  src/progress.cpp
  src/sim.cpp
)
target_include_directories(_culture PRIVATE src)
target_link_libraries(_culture PRIVATE culture_compiler culture_export culture_model culture_agents
  culture_dialogue culture_experiment culture_explain culture_argu culture_vm
  culture_random culture_results culture_study culture_study_gather culture_sim
  culture_sim_views culture_sim_study culture_base culture_fmt culture_version nlohmann_json::nlohmann_json culture_warnings)
# A shared object: its libraries bring in the shared builds of the C libraries (archives.cmake).
set_target_properties(_culture PROPERTIES CULTURE_LINK_SHARED ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/culture)

# The pure-Python files, copied next to the extension whenever they change.
set(culture_python_files __init__.py _solve.py _results.py _study.py _sim.py py.typed
  _culture.pyi)
set(culture_python_outputs "")
foreach(file IN LISTS culture_python_files)
  set(out ${CMAKE_BINARY_DIR}/python/culture/${file})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/culture/${file} ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/culture/${file} VERBATIM)
  list(APPEND culture_python_outputs ${out})
endforeach()
add_custom_target(culture_python ALL DEPENDS _culture ${culture_python_outputs})

# The pytest suite (python/tests), against this build's package and driver, in two tests: the
# tests marked `slow` (they draw every report's figures with matplotlib, most of the suite's
# time) are python_module_figures, labelled slow; the rest is python_module. Both run in
# `make test` (test-release runs every label; the sanitizer builds have no module).
foreach(part IN ITEMS module module_figures)
  if(part STREQUAL module)
    set(marks "not slow")
    set(labels python)
  else()
    set(marks slow)
    set(labels "python;slow")
  endif()
  add_test(NAME python_${part}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -m "${marks}"
      ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_${part} PROPERTIES LABELS "${labels}" ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CULTURE_BIN=$<TARGET_FILE:culture>;PYTHONDONTWRITEBYTECODE=1")
endforeach()

# The C++ half of python/bench/bench_play.py (the Python overhead figures in python/README.md).
add_executable(bench_python_play bench/bench_play.cpp)
target_link_libraries(bench_python_play PRIVATE culture_compiler culture_experiment culture_agents
  culture_random culture_warnings)
set_target_properties(bench_python_play PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
