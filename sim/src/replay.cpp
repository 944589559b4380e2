#include "culture/sim/replay.h"

#include "culture/base/text.h"
#include "culture/explain/explain.h"
#include "culture/explain/values.h"
#include "culture/sim/encounter.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace culture::sim {

extern const char* const kReplayTemplate; // replay/replay.html, compiled in

namespace {

double rounded(double x, double unit) {
    return std::round(x / unit) * unit;
}

int step_or_minus(std::uint32_t step) {
    return step == kNever ? -1 : static_cast<int>(step);
}

nlohmann::json run_json(const RunRecord& run) {
    nlohmann::json r;
    r["kind"] = run_kind_name(run.kind);
    r["steps"] = run.steps;
    r["arrived"] = run.arrived;
    r["collisions"] = run.collisions;
    r["hit_step_limit"] = run.hit_step_limit;
    nlohmann::json paths = nlohmann::json::array(), done = nlohmann::json::array(),
                   depart = nlohmann::json::array();
    for (const BoatTrack& t : run.boats) {
        nlohmann::json flat = nlohmann::json::array();
        for (const PathSample& s : t.path) {
            flat.push_back(rounded(s.x, 0.1));
            flat.push_back(rounded(s.y, 0.1));
            flat.push_back(rounded(s.heading, 0.001));
            flat.push_back(rounded(s.speed, 0.1));
        }
        paths.push_back(std::move(flat));
        done.push_back(step_or_minus(t.done_step));
        depart.push_back(step_or_minus(t.depart_step));
    }
    r["paths"] = std::move(paths);
    r["done"] = std::move(done);
    r["depart"] = std::move(depart);
    r["obstacle_hits"] = run.obstacle_hits;
    nlohmann::json pairs = nlohmann::json::array();
    for (const PairEvents& e : run.pairs) {
        pairs.push_back({{"met", step_or_minus(e.met)},
                         {"activated", step_or_minus(e.activated)},
                         {"critical", step_or_minus(e.critical)},
                         {"encounter",
                          e.encounter == kNoEncounter
                              ? std::string()
                              : std::string(encounter_name(static_cast<Encounter>(e.encounter)))}});
    }
    r["pairs"] = std::move(pairs);
    return r;
}

// The culture as the page shows it: every name, sentence and label clipped to
// base::kMaxShownChars characters, so that a page, which repeats sentences in every dialogue's
// explanation, grows with the moves it shows, not with the sentences' length (three 1 MB
// sentences made a 118 MB page).
model::Culture shown_culture(const model::Culture& culture) {
    model::Culture c = culture;
    auto clip = [](std::string& text) { text = base::clip_text(text); };
    clip(c.name);
    clip(c.description);
    for (model::Feature& f : c.features) {
        clip(f.name);
        clip(f.label);
        clip(f.unit);
        clip(f.unit_plural);
        for (std::string& v : f.values) {
            clip(v);
        }
    }
    for (model::Argument& a : c.arguments) {
        clip(a.name);
        clip(a.sentence);
        clip(a.hypothesis_sentence);
    }
    for (model::Agent& a : c.agents) {
        clip(a.name);
        clip(a.display_name);
    }
    return c;
}

} // namespace

std::string view_title(const ReplayInput& in) {
    return base::clip_text(in.culture.name) + ": " + base::clip_text(in.scenario_title);
}

std::string replay_html(const ReplayInput& in) {
    const SimParams& p = in.params;
    const model::Culture culture = shown_culture(in.culture);
    const Water& water = in.scenario.water;
    nlohmann::json data;
    data["culture"] = culture.name;
    data["title"] = view_title(in);
    data["scenario"] = base::clip_text(in.scenario_name);
    data["rules"] = road_rules_name(in.scenario.rules);
    data["strategy"] = in.strategy;
    data["budget"] = in.budget;
    data["seed"] = in.seed;
    data["trial"] = in.trial;
    nlohmann::json obstacles = nlohmann::json::array();
    for (const Polygon& o : water.obstacles) {
        nlohmann::json points = nlohmann::json::array();
        for (const Eigen::Vector2d& v : o.points) {
            points.push_back({v.x(), v.y()});
        }
        obstacles.push_back({{"name", base::clip_text(o.name)}, {"points", std::move(points)}});
    }
    data["world"] = {{"min", {water.min.x(), water.min.y()}},
                     {"max", {water.max.x(), water.max.y()}},
                     {"obstacles", std::move(obstacles)},
                     {"r_max", p.field.r_max},
                     {"r_crit", p.field.r_crit},
                     {"hz", p.run.hz},
                     {"path_every", p.run.path_every}};
    nlohmann::json boats = nlohmann::json::array();
    for (std::size_t i = 0; i < in.scenario.boats.size(); ++i) {
        const BoatPlan& plan = in.scenario.boats[i];
        boats.push_back({{"fleet", plan.fleet},
                         {"fleet_name", base::clip_text(in.scenario.fleet_names[plan.fleet])},
                         {"start", {plan.start.x(), plan.start.y()}},
                         {"goal", {plan.goal.x(), plan.goal.y()}},
                         {"description", explain::format_values(culture, in.boats[i].values)}});
    }
    data["boats"] = std::move(boats);
    nlohmann::json runs = nlohmann::json::array();
    for (const RunRecord& run : in.workspace.runs) {
        runs.push_back(run_json(run));
    }
    data["runs"] = std::move(runs);
    const auto n = static_cast<std::uint32_t>(in.scenario.boats.size());
    nlohmann::json dialogues = nlohmann::json::array();
    for (const auto& [pair, transcript] : in.transcripts) {
        const auto [a, b] = pair;
        const std::size_t index = pair_index(a, b, n);
        const PairVerdict& v = in.verdicts[index];
        const double r_act = p.field.r_max - v.spent_share * (p.field.r_max - p.field.r_crit);
        dialogues.push_back(
            {{"a", a},
             {"b", b},
             {"pair", index},
             {"winner", v.winner == 0 ? a : b},
             {"objective", v.objective == 0 ? a : b},
             {"conceded", v.conceded},
             {"z", transcript.spent(model::Role::Pro) + transcript.spent(model::Role::Opp)},
             {"r_act", r_act},
             {"text", explain::explain(culture, transcript)}});
    }
    data["dialogues"] = std::move(dialogues);

    // Sentences, labels and names are user text: escaped for <script> (base::script_json).
    const std::string json = base::script_json(data.dump());
    std::string page = kReplayTemplate;
    const std::string marker = "/*REPLAY_DATA*/null";
    const std::size_t at = page.find(marker);
    if (at == std::string::npos) {
        throw std::logic_error("the replay template has lost its data marker");
    }
    page.replace(at, marker.size(), json);
    return page;
}

} // namespace culture::sim
