#include "culture/sim/trial.h"

#include <cmath>
#include <ctime>

namespace culture::sim {

namespace {

// CPU time of the calling thread: the breakdown stays meaningful on a loaded machine.
double thread_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The boat's path at 1 Hz (every frechet_every-th sample, and its last position).
void resample(const BoatTrack& track, std::uint32_t every, std::vector<Eigen::Vector2d>& out) {
    out.clear();
    for (std::size_t k = 0; k < track.path.size(); k += every) {
        out.emplace_back(track.path[k].x, track.path[k].y);
    }
    if (!track.path.empty() && (track.path.size() - 1) % every != 0) {
        out.emplace_back(track.path.back().x, track.path.back().y);
    }
}

} // namespace

std::uint32_t under_way(const RunRecord& run, std::uint32_t boat) {
    const BoatTrack& t = run.boats[boat];
    const std::uint32_t end = t.done_step == kNever ? run.steps : t.done_step;
    return t.depart_step < end ? end - t.depart_step : 0;
}

ComfortAreas comfort_areas(const BoatTrack& track, std::uint32_t steps, const RunParams& p) {
    ComfortAreas areas;
    const auto first = static_cast<std::uint32_t>(std::floor(p.trim * steps));
    const auto last = static_cast<std::uint32_t>(std::ceil((1.0 - p.trim) * steps));
    const double dt = p.dt();
    // Jerk needs the step before, so the window starts one step in.
    for (std::uint32_t k = std::max(first, 1U) + 1; k < last; ++k) {
        const double a0 = track.lat_accel[k - 1], a1 = track.lat_accel[k];
        const double before = track.lat_accel[k - 2];
        const double j0 = (a0 - before) / dt, j1 = (a1 - a0) / dt;
        const double y0 = track.yaw_rate[k - 1], y1 = track.yaw_rate[k];
        areas.lat_accel += 0.5 * (std::abs(a0) + std::abs(a1)) * dt;
        areas.yaw_rate += 0.5 * (std::abs(y0) + std::abs(y1)) * dt;
        areas.lat_jerk += 0.5 * (std::abs(j0) + std::abs(j1)) * dt;
    }
    return areas;
}

TrialResult evaluate_trial(const Scenario& scenario, const Verdicts& verdicts,
                           const SimParams& params, TrialWorkspace& ws) {
    const auto n = static_cast<std::uint32_t>(scenario.boats.size());
    TrialResult result;
    const double physics_start = thread_seconds();
    for (RunKind kind : kRunKinds) {
        const auto k = static_cast<std::size_t>(kind);
        run_world(scenario, verdicts, kind, params, ws.world, ws.runs[k]);
        const RunRecord& r = ws.runs[k];
        result.runs[k] = {r.steps,      r.hit_step_limit, r.arrived,
                          r.collisions, r.min_separation, r.obstacle_hits};
    }
    ws.physics_seconds += thread_seconds() - physics_start;

    const RunRecord& nominal = ws.runs[static_cast<std::size_t>(RunKind::Nominal)];
    const RunRecord& subjective = ws.runs[static_cast<std::size_t>(RunKind::Subjective)];
    const RunRecord& objective = ws.runs[static_cast<std::size_t>(RunKind::Objective)];
    for (std::size_t p = 0; p < verdicts.size(); ++p) {
        const PairEvents& ev = nominal.pairs[p];
        if (ev.met != kNever) {
            ++result.dialogues;
            result.conceded += verdicts[p].conceded ? 1U : 0U;
            result.unfair_winner += verdicts[p].winner != verdicts[p].objective ? 1U : 0U;
            EncounterSummary& e = result.encounters[ev.encounter];
            ++e.pairs;
            e.collisions += ev.collisions;
            e.min_separation = std::min(e.min_separation, static_cast<double>(ev.min_distance));
            e.culture_agrees += has_stand_on(static_cast<Encounter>(ev.encounter)) &&
                                ev.give_way != verdicts[p].winner;
        }
    }

    const double frechet_start = thread_seconds();
    const std::uint32_t every = params.run.frechet_every;
    auto frechet = [&](const RunRecord& x, const RunRecord& y, std::uint32_t boat) {
        resample(x.boats[boat], every, ws.resampled[0]);
        resample(y.boats[boat], every, ws.resampled[1]);
        return ws.frechet.distance(ws.resampled[0], ws.resampled[1]);
    };
    result.boats.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        BoatMetrics& m = result.boats[i];
        if (nominal.boats[i].depart_step == kNever) {
            m.sailed = false; // no path to compare, no ride: no metrics
            ++result.not_departed;
            continue;
        }
        const ComfortAreas c = comfort_areas(nominal.boats[i], under_way(nominal, i), params.run);
        m.lat_accel_area = c.lat_accel;
        m.yaw_rate_area = c.yaw_rate;
        m.lat_jerk_area = c.lat_jerk;
        m.objective_unfairness = frechet(nominal, objective, i);
        m.subjective_unfairness = frechet(nominal, subjective, i);
        m.subjectivity_gap = frechet(subjective, objective, i);
        m.min_separation = std::numeric_limits<double>::infinity();
        for (std::uint32_t j = 0; j < n; ++j) {
            if (j != i) {
                const std::size_t p = i < j ? pair_index(i, j, n) : pair_index(j, i, n);
                m.min_separation =
                    std::min(m.min_separation, static_cast<double>(nominal.pairs[p].min_distance));
            }
        }
    }
    ws.frechet_seconds += thread_seconds() - frechet_start;
    return result;
}

} // namespace culture::sim
