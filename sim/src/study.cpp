// The boat study's units on the one runner (study.h). Seeds follow the one rule
// (culture/base/seeds.h): trial t's scenario, boats and dialogues come from base::trial_seed(run
// seed, t), the same for every strategy, so that strategies are compared on the same trials; the
// privacy experiment draws from the run's Privacy stream.

#include "culture/sim/study.h"

#include "culture/base/error.h"
#include "culture/base/rng.h"
#include "culture/base/seeds.h"
#include "culture/dialogue/tables.h"
#include "culture/model/serialize.h"
#include "culture/sim/encounter.h"
#include "culture/sim/negotiate.h"
#include "culture/sim/scenario.h"
#include "culture/sim/trial.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <set>

namespace culture::sim {

// A scenario refuses departures the longest run could not reach (scenario.h).
static_assert(kMaxStepLimit / RunParams{}.hz == kMaxScenarioSeconds);

namespace {

// "head_on", "crossing", "overtaking", "clear": the trial table's column names.
std::string encounter_column(Encounter type) {
    std::string name(encounter_name(type));
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
}

std::int64_t fixed(double value, double unit) {
    return std::isfinite(value) ? std::llround(value / unit) : -1;
}

double thread_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Everything one thread needs.
struct Worker {
    std::unique_ptr<experiment::Worker> dialogue; // on the study's context, every strategy
    std::unique_ptr<TrialWorkspace> trial = std::make_unique<TrialWorkspace>();
    double dialogue_seconds = 0, privacy_seconds = 0;
    std::string rows; // the trial's trajectories, when written
};

class BoatWork final : public study::UnitWork {
  public:
    BoatWork(const model::Culture& culture, const StudyOptions& o, const results::RunInfo& info)
        : o_(o), info_(info), context_(make_context(culture, o.strategies)) {
        params_.run.max_steps = o.step_limit;
        for (const std::string& s : o.strategies) {
            negotiators_.push_back(std::make_unique<Negotiator>(context_, s, o.budget));
        }
    }

    std::vector<std::int64_t> units() const override {
        std::vector<std::int64_t> out;
        const auto strategies = static_cast<std::int64_t>(o_.strategies.size());
        for (std::int64_t u = 0; u < strategies * o_.trials; ++u) {
            out.push_back(u);
        }
        for (std::int64_t s = 0; o_.privacy_dialogues > 0 && s < strategies; ++s) {
            out.push_back(kPrivacyUnit + s);
        }
        return out;
    }

    void start(unsigned threads) override {
        workers_.resize(threads);
        for (Worker& w : workers_) {
            w.dialogue = std::make_unique<experiment::Worker>(*context_);
        }
    }

    results::UnitRows compute(unsigned thread, std::int64_t unit) override {
        Worker& w = workers_[thread];
        if (unit >= kPrivacyUnit) {
            const std::lock_guard lock(privacy_mutex_);
            if (privacy_agents_.empty()) { // drawn once, by whichever thread needs them first
                privacy_agents_ = negotiators_[0]->draw_boats(privacy_seed(), o_.privacy_agents);
            }
        }
        return unit >= kPrivacyUnit ? privacy_unit(w, unit) : trial_unit(w, unit);
    }

    std::string phases() const override {
        double dialogues = 0, physics = 0, frechet = 0, privacy = 0;
        for (const Worker& w : workers_) {
            dialogues += w.dialogue_seconds;
            privacy += w.privacy_seconds;
            physics += w.trial->physics_seconds;
            frechet += w.trial->frechet_seconds;
        }
        return fmt::format("CPU: dialogues {:.2f} s, physics {:.2f} s, Frechet {:.2f} s, privacy "
                           "experiment {:.2f} s",
                           dialogues, physics, frechet, privacy);
    }

  private:
    std::uint64_t privacy_seed() const {
        return base::stream_seed(o_.seed, base::RunStream::Privacy, 0);
    }

    results::UnitRows trial_unit(Worker& w, std::int64_t unit) {
        const auto s = static_cast<std::size_t>(unit / o_.trials);
        const auto trial = static_cast<std::uint64_t>(unit % o_.trials);
        const Negotiator& negotiator = *negotiators_[s];
        const std::uint64_t seed = base::trial_seed(o_.seed, trial);
        const Scenario scenario = draw_scenario(o_.scenario, seed);
        const auto n = static_cast<std::uint32_t>(scenario.boats.size());
        const double start = thread_seconds();
        const std::vector<model::Agent> boats = negotiator.draw_boats(seed, n);
        const Verdicts verdicts = negotiator.negotiate(boats, seed, *w.dialogue);
        w.dialogue_seconds += thread_seconds() - start;
        const TrialResult r = evaluate_trial(scenario, verdicts, params_, *w.trial);
        if (o_.trajectories != nullptr) {
            w.rows.clear();
            append_trajectories(w.rows, w.trial->runs, scenario, params_.run, o_.strategies[s],
                                trial);
            o_.trajectories->add(unit, w.rows);
        }

        results::UnitRows rows(info_, unit);
        auto t = rows.row("trial");
        t.set("unit", unit).set("strategy", static_cast<std::int64_t>(s));
        t.set("trial", static_cast<std::int64_t>(trial));
        for (RunKind kind : kRunKinds) {
            const RunSummary& run = r.runs[static_cast<std::size_t>(kind)];
            const std::string name(run_kind_name(kind));
            t.set(name + "_steps", run.steps)
                .set(name + "_step_limit", run.hit_step_limit ? 1 : 0)
                .set(name + "_arrived", run.arrived)
                .set(name + "_collisions", run.collisions)
                .set(name + "_min_separation", fixed(run.min_separation, 1e-3))
                .set(name + "_obstacle_hits", run.obstacle_hits);
        }
        t.set("dialogues", r.dialogues).set("conceded", r.conceded);
        t.set("unfair_winner", r.unfair_winner).set("not_departed", r.not_departed);
        for (Encounter type : kEncounters) {
            const EncounterSummary& e = r.encounters[static_cast<std::size_t>(type)];
            const std::string name = encounter_column(type);
            t.set(name, e.pairs)
                .set(name + "_collisions", e.collisions)
                .set(name + "_min_separation", fixed(e.min_separation, 1e-3))
                .set(name + "_culture_agrees", e.culture_agrees);
        }
        for (std::uint32_t i = 0; i < n; ++i) {
            const BoatMetrics& m = r.boats[i];
            if (!m.sailed) {
                continue; // no metrics: counted in the trial's not_departed
            }
            rows.row("boat")
                .set("unit", unit)
                .set("boat", i)
                .set("strategy", static_cast<std::int64_t>(s))
                .set("trial", static_cast<std::int64_t>(trial))
                .set("lat_accel_area", fixed(m.lat_accel_area, 1e-6))
                .set("yaw_rate_area", fixed(m.yaw_rate_area, 1e-6))
                .set("lat_jerk_area", fixed(m.lat_jerk_area, 1e-6))
                .set("objective_unfairness", fixed(m.objective_unfairness, 1e-3))
                .set("subjective_unfairness", fixed(m.subjective_unfairness, 1e-3))
                .set("subjectivity_gap", fixed(m.subjectivity_gap, 1e-3))
                .set("min_separation", fixed(m.min_separation, 1e-3));
        }
        if (trial < o_.path_trials) {
            const std::uint32_t every = params_.run.frechet_every;
            for (std::size_t k = 0; k < kRunKinds.size(); ++k) {
                for (std::uint32_t i = 0; i < n; ++i) {
                    const BoatTrack& track = w.trial->runs[k].boats[i];
                    std::int64_t sample = 0;
                    for (std::size_t j = 0; j < track.path.size(); j += every, ++sample) {
                        rows.row("path")
                            .set("unit", unit)
                            .set("run", static_cast<std::int64_t>(k))
                            .set("boat", i)
                            .set("sample", sample)
                            .set("x", fixed(track.path[j].x, 0.1))
                            .set("y", fixed(track.path[j].y, 0.1));
                    }
                }
            }
        }
        rows.finish();
        return rows;
    }

    // Unrestricted dialogues between random pairs of the privacy population: how much privacy
    // each needed, as a histogram of z. The pairs and seeds are the same for every strategy.
    results::UnitRows privacy_unit(Worker& w, std::int64_t unit) {
        const auto s = static_cast<std::size_t>(unit - kPrivacyUnit);
        const double start = thread_seconds();
        const std::uint64_t seed = privacy_seed();
        base::Rng rng(base::stream_seed(seed, base::TrialStream::PrivacyPairs));
        std::map<std::int32_t, std::int64_t> histogram; // sparse: z may reach 2^31 - 1
        const std::vector<model::Agent>& agents = privacy_agents_;
        for (std::uint32_t k = 0; k < o_.privacy_dialogues; ++k) {
            const auto a = static_cast<std::size_t>(rng.below(agents.size()));
            auto b = static_cast<std::size_t>(rng.below(agents.size() - 1));
            b += b >= a ? 1 : 0;
            std::int32_t z = 0;
            negotiators_[s]->play(agents[a], agents[b], dialogue::kUnlimitedBudget,
                                  base::stream_seed(seed, base::TrialStream::Dialogue, k),
                                  *w.dialogue, &z, false);
            ++histogram[z];
        }
        results::UnitRows rows(info_, unit);
        for (const auto& [z, n] : histogram) { // ascending z
            rows.row("privacy")
                .set("unit", unit)
                .set("cost", z)
                .set("strategy", static_cast<std::int64_t>(s))
                .set("dialogues", n);
        }
        rows.finish();
        w.privacy_seconds += thread_seconds() - start;
        return rows;
    }

    const StudyOptions& o_;
    const results::RunInfo& info_; // the tables rows are built through
    SimParams params_;
    std::shared_ptr<const experiment::Context> context_;   // every strategy of the study
    std::vector<std::unique_ptr<Negotiator>> negotiators_; // by strategy, on context_
    std::vector<Worker> workers_;                          // by thread
    std::mutex privacy_mutex_;
    std::vector<model::Agent> privacy_agents_;
};

} // namespace

void validate(const StudyOptions& o) {
    if (o.scenario.fleets.empty() && o.scenario.arrivals.max == 0) {
        throw base::UsageError("the study's scenario has no vessels");
    }
    if (o.trials == 0 || o.trials > kMaxTrials) {
        throw base::UsageError(
            fmt::format("--trials {}: give 1..{} (per strategy)", o.trials, kMaxTrials));
    }
    if (o.strategies.empty()) {
        throw base::UsageError("--strategies names no strategy");
    }
    if (std::set<std::string>(o.strategies.begin(), o.strategies.end()).size() !=
        o.strategies.size()) {
        throw base::UsageError("--strategies names a strategy twice");
    }
    if (o.privacy_dialogues > kMaxPrivacyDialogues) {
        throw base::UsageError(fmt::format("--privacy-dialogues {}: at most {} per strategy",
                                           o.privacy_dialogues, kMaxPrivacyDialogues));
    }
    if (o.privacy_agents > kMaxPrivacyAgents) {
        throw base::UsageError(fmt::format("--privacy-agents {}: at most {} (each is held in "
                                           "memory)",
                                           o.privacy_agents, kMaxPrivacyAgents));
    }
    if (o.privacy_dialogues > 0 && o.privacy_agents < 2) {
        throw base::UsageError("--privacy-agents: the privacy experiment needs at least 2 agents");
    }
    if (o.step_limit == 0 || o.step_limit > kMaxStepLimit) {
        throw base::UsageError(
            fmt::format("--step-limit {}: give 1..{}", o.step_limit, kMaxStepLimit));
    }
}

std::vector<results::TableSchema> study_tables() {
    using results::count;
    using results::fixed;
    // -1: not finite (no other boat, say). Fixed point: the value in SI units x 10^decimals.
    auto metre = [](std::string name, int decimals, std::int64_t min = 0) {
        return results::with_special(fixed(std::move(name), decimals, "m", min), -1, "none");
    };
    const results::Column strategy = results::index("strategy", "strategies");
    results::TableSchema trial{"trial", {count("unit")}, {strategy, count("trial")}};
    for (RunKind kind : kRunKinds) {
        const std::string r(run_kind_name(kind));
        trial.values.insert(trial.values.end(),
                            {count(r + "_steps"), results::integer(r + "_step_limit", 0, 1),
                             count(r + "_arrived"), count(r + "_collisions"),
                             metre(r + "_min_separation", 3), count(r + "_obstacle_hits")});
    }
    trial.values.insert(trial.values.end(), {count("dialogues"), count("conceded"),
                                             count("unfair_winner"), count("not_departed")});
    for (Encounter type : kEncounters) { // the Nominal run's pairs by encounter
        const std::string e = encounter_column(type);
        trial.values.insert(trial.values.end(),
                            {count(e), count(e + "_collisions"), metre(e + "_min_separation", 3),
                             count(e + "_culture_agrees")});
    }
    const std::int64_t lowest = std::numeric_limits<std::int64_t>::min() + 1;
    return {
        trial,
        {"boat",
         {count("unit"), count("boat")},
         {strategy, count("trial"),
          results::with_special(fixed("lat_accel_area", 6, "m/s"), -1, "none"),
          results::with_special(fixed("yaw_rate_area", 6, "rad"), -1, "none"),
          results::with_special(fixed("lat_jerk_area", 6, "m/s^2"), -1, "none"),
          metre("objective_unfairness", 3), metre("subjective_unfairness", 3),
          metre("subjectivity_gap", 3), metre("min_separation", 3)}},
        {"path",
         {count("unit"), count("run"), count("boat"), count("sample")},
         {fixed("x", 1, "m", lowest), fixed("y", 1, "m", lowest)}},
        {"privacy",
         {count("unit"), results::integer("cost", 0, std::numeric_limits<std::int32_t>::max())},
         {strategy, count("dialogues")}},
    };
}

results::RunInfo study_info(const model::Culture& culture, const StudyOptions& o) {
    SimParams params;
    params.run.max_steps = o.step_limit;
    results::RunInfo info;
    // The scenario's identity is its content (scenario_hash): its file, name and title are facts.
    info.kind = kStudyKind;
    info.params = {
        // The culture's identity is its content (model::content_hash): a renamed file or its
        // .cbin resumes and merges; its file name is a fact.
        {"culture_digest", fmt::format("{:016x}", model::content_hash(culture))},
        {"seed", std::to_string(o.seed)},
        {"trials", std::to_string(o.trials)},
        {"strategies", results::join(o.strategies, ",")},
        {"budget", std::to_string(o.budget)},
        {"privacy_agents", std::to_string(o.privacy_agents)},
        {"privacy_dialogues", std::to_string(o.privacy_dialogues)},
        {"path_trials", std::to_string(o.path_trials)},
        {"step_limit", std::to_string(o.step_limit)},
        {"model", model_identity(params)},
        {"scenario_digest", fmt::format("{:016x}", scenario_hash(o.scenario))},
    };
    info.tables = study_tables();
    return info;
}

study::RunSummary run_study(const model::Culture& culture, const StudyOptions& o,
                            const study::RunControl& control) {
    validate(o);
    const results::RunInfo info = study_info(culture, o);
    BoatWork work(culture, o, info); // checks the culture, the strategies and the budget first
    return study::run_units(info, study_facts(culture, o), control, work);
}

std::vector<std::pair<std::string, std::string>> study_facts(const model::Culture& culture,
                                                             const StudyOptions& o) {
    return {{"culture", o.culture_label},         {"culture_name", culture.name},
            {"scenario", o.scenario_label},       {"scenario_name", o.scenario.name},
            {"scenario_title", o.scenario.title}, {"scenario_water", water_text(o.scenario.water)}};
}

} // namespace culture::sim
