// agents and study: the agents of the loaded culture (its samples and drawn ones) and a small
// in-memory fairness study, a budget sweep over pairs drawn from the culture's population.
#include "culture/agents/population.h"
#include "culture/base/seeds.h"
#include "culture/experiment/experiment.h"
#include "state.h"

#include <fmt/format.h>

namespace culture::serve {

namespace {

constexpr std::int64_t kMaxDrawn = 1000;
constexpr std::int64_t kMaxPairs = 100000;
constexpr std::int64_t kMaxSweepBudget = 200;

std::string value_text(const model::Feature& f, model::Value v) {
    if (f.kind == model::FeatureKind::Int) {
        return std::to_string(v);
    }
    return f.values.at(static_cast<std::size_t>(v));
}

// An agent as a page shows and edits it: its values by feature, and the one-line description
// (`name:feature=value,...`) that play and omega accept back.
Json agent_json(const model::Culture& c, const model::Agent& a) {
    Json values = Json::object();
    std::string spec = a.name + ":";
    for (std::size_t f = 0; f < c.features.size(); ++f) {
        const std::string text = value_text(c.features[f], a.values[f]);
        values[c.features[f].name] = text;
        spec += fmt::format("{}{}={}", f == 0 ? "" : ",", c.features[f].name, text);
    }
    return {{"name", a.name}, {"values", values}, {"spec", spec}};
}

std::uint64_t seed_field(const Json& request) {
    const Json* seed = field(request, "seed");
    if (seed == nullptr) {
        return 1;
    }
    if (!seed->is_number_unsigned()) {
        throw RequestError{"request", "\"seed\" must be an integer >= 0"};
    }
    return seed->get<std::uint64_t>();
}

model::Agent drawn(const model::Culture& c, std::string name, std::uint64_t seed,
                   std::uint64_t trial, std::uint64_t index) {
    agents::Parsed<model::Agent> a = agents::draw_agent(c, std::move(name), seed, trial, index);
    if (auto* error = std::get_if<agents::SpecError>(&a)) {
        throw RequestError{"agent", error->message};
    }
    return std::get<model::Agent>(std::move(a));
}

// The strategies a study request names (default defensive), each checked against the loaded
// culture's ("did you mean" for a bad name).
std::vector<std::string> strategies_field(Server::State& s, const Json& request) {
    std::vector<std::string> names{"defensive"};
    if (const Json* given = field(request, "strategies")) {
        if (!given->is_array() || given->empty() || given->size() > 16) {
            throw RequestError{"request", "\"strategies\" must be an array of 1..16 names"};
        }
        names.clear();
        for (const Json& n : *given) {
            if (!n.is_string()) {
                throw RequestError{"request", "\"strategies\" must be an array of names"};
            }
            names.push_back(n.get<std::string>());
            strategy(s.culture(), names.back());
        }
    }
    return names;
}

// A chunk of a study's pairs: {"pairs": N, "from": A, "to": B, "budgets": G, "seed"}.
struct Chunk {
    std::uint64_t from = 0, to = 0;
    std::size_t budgets = 0;
    std::uint64_t seed = 1;
};

Chunk chunk_fields(const Json& request) {
    const std::int64_t pairs = integer_field(request, "pairs", 1, kMaxPairs, 20);
    Chunk chunk;
    chunk.from = static_cast<std::uint64_t>(integer_field(request, "from", 0, pairs, 0));
    chunk.to = static_cast<std::uint64_t>(
        integer_field(request, "to", static_cast<std::int64_t>(chunk.from), pairs, pairs));
    chunk.budgets =
        static_cast<std::size_t>(integer_field(request, "budgets", 0, kMaxSweepBudget, 20));
    chunk.seed = seed_field(request);
    return chunk;
}

// What a study request sets up: its chunk and strategies, the loaded culture's experiment
// context for its motion, and a worker.
struct StudyRun {
    StudyRun(Server::State& s, const Json& request)
        : culture(s.culture().culture), chunk(chunk_fields(request)),
          names(strategies_field(s, request)),
          context(culture, culture.nodes[opening(s.culture(), request)].argument, names),
          worker(context) {}
    const model::Culture& culture;
    Chunk chunk;
    std::vector<std::string> names;
    experiment::Context context;
    experiment::Worker worker;
};

// Pair k of a study: its agents drawn as agents 0 and 1 of trial k of the run seed (`culture
// study`'s rule), and the seed of its dialogues.
struct Pair {
    model::Agent pro, opp;
    std::uint64_t dialogue_seed;
};

Pair study_pair(const model::Culture& c, std::uint64_t seed, std::uint64_t k) {
    return {drawn(c, "pro", seed, k, 0), drawn(c, "opp", seed, k, 1),
            base::stream_seed(base::trial_seed(seed, k),
                              static_cast<std::uint8_t>(base::TrialStream::Dialogue), 0)};
}

} // namespace

// {"draw": N, "seed": S}: the features, the sample agents and N agents drawn from the
// population (agent k as `culture study` draws agent k of trial 0), and the strategies.
Json op_agents(Server::State& s, const Json& request) {
    const model::Culture& c = s.culture().culture;
    const auto count = static_cast<std::size_t>(integer_field(request, "draw", 0, kMaxDrawn, 0));
    const std::uint64_t seed = seed_field(request);
    Json features = Json::array();
    for (const model::Feature& f : c.features) {
        Json entry = {{"name", f.name}, {"cost", f.cost}};
        if (f.kind == model::FeatureKind::Int) {
            entry["min"] = f.min;
            entry["max"] = f.max;
        } else {
            entry["values"] = f.values;
        }
        features.push_back(std::move(entry));
    }
    Json samples = Json::array();
    for (const model::Agent& a : c.agents) {
        samples.push_back(agent_json(c, a));
    }
    Json draws = Json::array();
    for (std::size_t k = 0; k < count; ++k) {
        draws.push_back(agent_json(c, drawn(c, fmt::format("agent{}", k), seed, 0, k)));
    }
    Json strategies = Json::array();
    for (const std::string& name : dialogue::strategy_names()) {
        strategies.push_back(
            {{"name", name}, {"description", dialogue::strategy_description(name)}});
    }
    return {
        {"features", features}, {"samples", samples}, {"drawn", draws}, {"strategies", strategies}};
}

// {"pairs": N, "from": A, "to": B, "seed", "budgets": G, "strategies": [...]}: pairs A..B-1 of
// a study of N pairs (pair k: agents drawn as agent 0 and 1 of trial k), each pair's dialogue
// played at every budget 0..G under each strategy (both players). Answers, per strategy and
// budget, how many dialogues gave the objectively fair winner (omega). Chunks of one study add
// up to the whole: a caller shows progress by asking for them in turn.
Json op_study(Server::State& s, const Json& request) {
    StudyRun run(s, request);
    const model::Culture& c = run.culture;
    const auto [from, to, budgets, seed] = run.chunk;
    std::vector<std::vector<std::uint32_t>> fair(run.names.size(),
                                                 std::vector<std::uint32_t>(budgets + 1, 0));
    std::uint32_t omega_pro = 0;
    std::vector<dialogue::FastResult> results(budgets + 1);
    for (std::uint64_t k = from; k < to; ++k) {
        const Pair pair = study_pair(c, seed, k);
        const std::span<const base::Word> verdicts =
            run.worker.verdicts(pair.pro.values, pair.opp.values);
        std::vector<base::Word> bits(verdicts.begin(), verdicts.end()); // sweep reuses the buffer
        const dialogue::Role omega = run.worker.omega(bits);
        omega_pro += omega == dialogue::Role::Pro ? 1U : 0U;
        for (std::size_t i = 0; i < run.names.size(); ++i) {
            const dialogue::Strategy& st = run.context.strategy(run.names[i]);
            run.worker.sweep(bits, st, st, pair.dialogue_seed, results,
                             {pair.pro.values, pair.opp.values});
            for (std::size_t g = 0; g <= budgets; ++g) {
                fair[i][g] += results[g].winner == omega ? 1U : 0U;
            }
        }
    }
    Json by_strategy = Json::array();
    for (std::size_t i = 0; i < run.names.size(); ++i) {
        by_strategy.push_back({{"strategy", run.names[i]}, {"fair", fair[i]}});
    }
    return {{"from", from},
            {"to", to},
            {"budgets", budgets},
            {"omega_pro", omega_pro},
            {"strategies", by_strategy}};
}

// {"pairs", "from", "to", "budgets": G, "strategies", "seed", "motion"}: the author's audit
// (`culture study culture`'s, experiment::Worker::audit_last) of a chunk of the pairs of `study`:
// each pair's dialogue played at every budget 0..G and without budgets. Answers, per strategy,
// `conceded` (dialogues the loser conceded holding a valid reason it could not afford) and, per
// argument, `unaffordable` (dialogues where it was such a reason) and `decided` (dialogues it
// ended as the unanswered last move), each an array over the budgets 0..G then unlimited.
Json op_audit(Server::State& s, const Json& request) {
    StudyRun run(s, request);
    const model::Culture& c = run.culture;
    const auto [from, to, budgets, seed] = run.chunk;
    const std::size_t rows = budgets + 2; // 0..G, then unlimited
    const std::size_t args = c.arguments.size();
    // [strategy][row][argument][2] as audit_last counts, and [strategy][row] conceded.
    std::vector<std::int64_t> counts(run.names.size() * rows * args * 2, 0);
    std::vector<std::int64_t> conceded(run.names.size() * rows, 0);
    for (std::uint64_t k = from; k < to; ++k) {
        const Pair pair = study_pair(c, seed, k);
        const std::span<const base::Word> bits =
            run.worker.verdicts(pair.pro.values, pair.opp.values);
        const dialogue::Descriptions descriptions{pair.pro.values, pair.opp.values};
        for (std::size_t i = 0; i < run.names.size(); ++i) {
            const dialogue::Strategy& st = run.context.strategy(run.names[i]);
            for (std::size_t row = 0; row < rows; ++row) {
                const dialogue::FastResult r =
                    row + 1 == rows ? run.worker.play_unrestricted(bits, st, st, pair.dialogue_seed,
                                                                   descriptions)
                                    : run.worker.play(bits,
                                                      {static_cast<std::int32_t>(row),
                                                       static_cast<std::int32_t>(row)},
                                                      st, st, pair.dialogue_seed, descriptions);
                run.worker.audit_last(r, bits.data(),
                                      {&counts[((i * rows) + row) * args * 2], args * 2});
                conceded[i * rows + row] += r.end == dialogue::EndKind::Conceded ? 1 : 0;
            }
        }
    }
    Json by_strategy = Json::array();
    for (std::size_t i = 0; i < run.names.size(); ++i) {
        Json arguments = Json::array();
        for (std::size_t a = 0; a < args; ++a) {
            std::vector<std::int64_t> unaffordable(rows), decided(rows);
            for (std::size_t row = 0; row < rows; ++row) {
                const std::int64_t* at = &counts[(((i * rows) + row) * args + a) * 2];
                unaffordable[row] = at[0];
                decided[row] = at[1];
            }
            arguments.push_back({{"unaffordable", unaffordable}, {"decided", decided}});
        }
        by_strategy.push_back(
            {{"strategy", run.names[i]},
             {"conceded", std::vector<std::int64_t>(
                              conceded.begin() + static_cast<std::ptrdiff_t>(i * rows),
                              conceded.begin() + static_cast<std::ptrdiff_t>((i + 1) * rows))},
             {"arguments", arguments}});
    }
    Json arguments = Json::array();
    for (const model::Argument& a : c.arguments) {
        arguments.push_back(
            {{"name", a.name}, {"hypothesis_cost", a.hypothesis_cost}, {"fact_cost", a.fact_cost}});
    }
    return {{"from", from},
            {"to", to},
            {"budgets", budgets},
            {"arguments", arguments},
            {"strategies", by_strategy}};
}

} // namespace culture::serve
