#pragma once
// The boat study (the paper's sections 6.4-6.6): `trials` trials per strategy at budget g, every
// strategy on the same scenarios and boats (trial t of every strategy shares its seed), plus the
// privacy-efficiency experiment: unrestricted dialogues between random pairs of agents drawn
// from the culture's population, per strategy. Results go to a results store (study kind
// "sim"), unit by unit, so that an interrupted run continues with --resume and `culture report`
// draws the figures. The content of the store depends only on the parameters: not on the number
// of threads, nor on interruptions.

#include "culture/model/culture.h"
#include "culture/results/store.h"
#include "culture/sim/params.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace culture::sim {

inline constexpr const char* kStudyKind = "sim";
// The largest step limit a run may have: a workspace keeps about 400 bytes per step.
inline constexpr std::uint32_t kMaxStepLimit = 120'000;

struct StudyOptions {
    std::string culture_label; // the culture's file, recorded in the store
    std::uint64_t seed = 1;
    std::uint32_t trials = 100; // per strategy
    std::vector<std::string> strategies{"random", "min_cost", "offensive", "defensive"};
    std::int32_t budget = 30;                // g per boat
    std::uint32_t privacy_agents = 1600;     // the privacy-efficiency experiment's population
    std::uint32_t privacy_dialogues = 48000; // per strategy
    std::uint32_t path_trials = 1;           // trials per strategy whose 1 Hz paths are kept
    // Steps after which a run ends with boats still under way (reported, never hidden).
    std::uint32_t step_limit = RunParams{}.max_steps;
    unsigned threads = 1;
    bool resume = false;
};

// CPU seconds summed over threads.
struct StudyTimings {
    double dialogues = 0, physics = 0, frechet = 0, privacy = 0, storage = 0;
    double wall = 0;
    std::uint64_t units_run = 0, units_skipped = 0;
};

// The store's description (kind, parameters, tables) for these options.
results::RunInfo study_info(const model::Culture& culture, const StudyOptions& options);
// The boat study's row tables, declared once: what the study writes and its report reads.
std::vector<results::TableSchema> study_tables();

// Runs the study into `out` (results::kStoreFile). `progress(done, total)` is called from the
// calling thread after every commit. Throws results::StoreError, CultureError or
// std::invalid_argument with a message for the user.
StudyTimings run_study(const model::Culture& culture, const StudyOptions& options,
                       const std::filesystem::path& out,
                       const std::function<void(std::uint64_t, std::uint64_t)>& progress = {});

// `culture report` for kind "sim": CSV tables under out/data, figures, out/summary.md.
void render_report(const results::Store& store, const std::filesystem::path& out);

} // namespace culture::sim
