#pragma once
// A trial: the three runs (Nominal, Subjective, Objective) of one scenario and one set of
// verdicts, and the per-boat metrics of the paper's sections 6.5-6.6:
//   ride quality (Nominal run): areas under |lateral acceleration|, |yaw rate| and
//     |lateral jerk| over the middle 80% of the boat's time under way (the first and last 10%,
//     the initial acceleration and the final braking, are dropped), trapezoid rule, per second;
//   objective unfairness  = Frechet(Nominal, Objective),
//   subjective unfairness = Frechet(Nominal, Subjective),
//   subjectivity gap      = Frechet(Subjective, Objective),
//     discrete Frechet distances of the boat's paths sampled at 1 Hz.

#include "culture/sim/encounter.h"
#include "culture/sim/frechet.h"
#include "culture/sim/run.h"

#include <array>
#include <cstdint>
#include <vector>

namespace culture::sim {

// A boat that never departed before the step limit (every run's: departures are the scenario's)
// has no metrics: sailed is false, the values are left at 0 and belong in no mean or test.
struct BoatMetrics {
    bool sailed = true;                 // departed in the run (all three runs alike)
    double lat_accel_area = 0.0;        // m/s (integral of |a_lat| dt)
    double yaw_rate_area = 0.0;         // rad
    double lat_jerk_area = 0.0;         // m/s^2
    double objective_unfairness = 0.0;  // m
    double subjective_unfairness = 0.0; // m
    double subjectivity_gap = 0.0;      // m
    double min_separation = 0.0;        // m, Nominal run, to any other boat under way
};

struct RunSummary {
    std::uint32_t steps = 0;
    bool hit_step_limit = false;
    std::uint32_t arrived = 0;
    std::uint32_t collisions = 0;
    double min_separation = 0.0;
    std::uint32_t obstacle_hits = 0;
};

// The pairs of one encounter type in the Nominal run (encounter.h); clear: the pairs that met
// (came within r_max) but never became an encounter.
struct EncounterSummary {
    std::uint32_t pairs = 0;      // pairs that met in this encounter
    std::uint32_t collisions = 0; // entries into collision_radius among them
    double min_separation = std::numeric_limits<double>::infinity(); // m
    // Crossing and overtaking: the dialogue gave right of way to COLREGs' stand-on vessel.
    std::uint32_t culture_agrees = 0;
};

struct TrialResult {
    std::array<RunSummary, 3> runs; // by RunKind
    std::vector<BoatMetrics> boats;
    std::uint32_t dialogues = 0;     // pairs that came within r_max in the Nominal run
    std::uint32_t conceded = 0;      // of those, dialogues ended by a concession
    std::uint32_t unfair_winner = 0; // of those, the dialogue's winner was not omega's
    std::uint32_t not_departed = 0;  // boats that never departed before the step limit
    std::array<EncounterSummary, kEncounters.size()> encounters; // by Encounter
};

// Steps from the boat's departure to its arrival (or the end of the run): the entries of its
// track's per-step series (lat_accel, yaw_rate), indexed from its departure.
std::uint32_t under_way(const RunRecord& run, std::uint32_t boat);

// The comfort areas of one boat's track over the middle of its `under_way` steps.
struct ComfortAreas {
    double lat_accel = 0.0, yaw_rate = 0.0, lat_jerk = 0.0;
};
ComfortAreas comfort_areas(const BoatTrack& track, std::uint32_t under_way,
                           const RunParams& params);

// Buffers of a trial: the three run records (readable after evaluate_trial, for the SVG and the
// replay), the world's state and the Frechet scratch. Use one per thread; a trial then allocates
// nothing once warm.
struct TrialWorkspace {
    std::array<RunRecord, 3> runs; // by RunKind
    World world;                   // the run under way
    FrechetSolver frechet;
    std::array<std::vector<Eigen::Vector2d>, 2> resampled;
    // CPU seconds of the thread, accumulated over trials (not part of any result).
    double physics_seconds = 0.0, frechet_seconds = 0.0;
};

TrialResult evaluate_trial(const Scenario& scenario, const Verdicts& verdicts,
                           const SimParams& params, TrialWorkspace& workspace);

} // namespace culture::sim
