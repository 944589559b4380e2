#pragma once
// One trial of a study, computed on a Pool: the agents (and, for random studies, the culture),
// the verifier bits and omega of every ordered pair (GT, computed once and shared by every
// strategy and budget), then the dialogues, folded straight into the counts the store keeps.
// Nothing of size pairs x budgets is ever held: memory is flat in trials and in budgets.

#include "culture/results/store.h"
#include "culture/study/options.h"
#include "pool.h"

#include <array>
#include <cstdint>

namespace culture::model {
struct Culture;
}

namespace culture::study {

// Wall-clock seconds per phase, summed over trials.
struct PhaseTimes {
    double setup = 0, verdicts = 0, ground_truth = 0, dialogues = 0;
};

class Engine {
  public:
    // `culture` is the study's culture (culture and tournament kinds); null for random studies,
    // which generate one per trial.
    Engine(const StudyOptions& options, const model::Culture* culture, Pool& pool);
    ~Engine();

    // The rows of trial `trial`, in the tables of run_info(options).
    results::UnitRows run(std::int64_t trial);
    const PhaseTimes& times() const { return times_; }

  private:
    struct Impl;
    Impl* impl_;
    PhaseTimes times_;
};

// The content hash of a compiled culture (xxHash of its .cbin image).

} // namespace culture::study
