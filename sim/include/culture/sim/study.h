#pragma once
// The boat study (the paper's sections 6.4-6.6), a study kind on the one study runner
// (culture/study/runner.h: store, --resume, --shard, merge, --mpi, progress, threads): `trials`
// trials per strategy at budget g, every strategy on the same scenarios and boats (trial t of
// every strategy shares its seed), plus the privacy-efficiency experiment: unrestricted
// dialogues between random pairs of agents drawn from the culture's population, per strategy.
// Units: trial t of strategy s is s * trials + t; the privacy experiment of strategy s is
// kPrivacyUnit + s. This file only computes units; it starts no thread.

#include "culture/model/culture.h"
#include "culture/results/store.h"
#include "culture/sim/params.h"
#include "culture/sim/scenario.h"
#include "culture/sim/trajectories.h"
#include "culture/study/runner.h"

#include <cstdint>
#include <string>
#include <vector>

namespace culture::sim {

inline constexpr const char* kStudyKind = "sim";
// The largest step limit a run may have: a workspace keeps about 400 bytes per step per boat.
inline constexpr std::uint32_t kMaxStepLimit = 120'000;
inline constexpr std::uint32_t kMaxTrials = 1'000'000;            // per strategy
inline constexpr std::uint32_t kMaxPrivacyAgents = 1'000'000;     // drawn and held
inline constexpr std::uint32_t kMaxPrivacyDialogues = 10'000'000; // per strategy
inline constexpr std::int64_t kPrivacyUnit = 1'000'000'000;

struct StudyOptions {
    std::string culture_label; // the culture's file, recorded as a fact (not a parameter)
    // The scenario every trial draws from (scenario_file.h); the store keys it by its content
    // (scenario_hash) and records its file, name and title as facts.
    ScenarioSpec scenario;
    std::string scenario_label;
    TrajectoryFile* trajectories = nullptr; // every trial's paths, when given (not owned)
    std::uint64_t seed = 1;
    std::uint32_t trials = 100; // per strategy
    std::vector<std::string> strategies{"random", "min_cost", "offensive", "defensive"};
    std::int32_t budget = 30;                // g per boat
    std::uint32_t privacy_agents = 1600;     // the privacy-efficiency experiment's population
    std::uint32_t privacy_dialogues = 48000; // per strategy
    std::uint32_t path_trials = 1;           // trials per strategy whose 1 Hz paths are kept
    // Steps after which a run ends with boats still under way (reported, never hidden).
    std::uint32_t step_limit = RunParams{}.max_steps;
};

// Refuses (base::UsageError, naming the option) what the study cannot run.
void validate(const StudyOptions& options);

// The store's description (kind, parameters with the culture's content hash and the model's
// identity, tables) for these options.
results::RunInfo study_info(const model::Culture& culture, const StudyOptions& options);
// The boat study's row tables, declared once: what the study writes and its report reads.
std::vector<results::TableSchema> study_tables();

// The facts a study records beside its parameters: the culture's file and name, the scenario's
// file, name and title (what the report's titles say).
std::vector<std::pair<std::string, std::string>> study_facts(const model::Culture& culture,
                                                             const StudyOptions& options);

// Runs the study on the runner. Throws base::Error (results::StoreError, CultureError, usage)
// with a message for the user.
study::RunSummary run_study(const model::Culture& culture, const StudyOptions& options,
                            const study::RunControl& control);

} // namespace culture::sim
