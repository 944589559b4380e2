# culture_experiment: the experiment context. A read-only per-culture Context (tables, opening,
# strategies) shared by any number of threads, and a per-thread Worker (verifier bits, omega,
# dialogues, budget sweeps). The threading contract is in experiment.h.
add_library(culture_experiment
  src/experiment.cpp
)
target_include_directories(culture_experiment PUBLIC include)
target_link_libraries(culture_experiment PUBLIC culture_dialogue culture_vm culture_model
  PRIVATE culture_warnings)
