// compile, play, omega, table: the culture loaded and its dialogues.
#include "culture/agents/agent_spec.h"
#include "culture/dialogue/dialogue.h"
#include "culture/dialogue/player.h"
#include "culture/explain/explain.h"
#include "culture/explain/json.h"
#include "culture/explain/of_dialogue.h"
#include "state.h"

#include <fmt/format.h>

namespace culture::serve {

namespace {

// An integer >= 0, "unlimited", or absent: the agent's budget, else the culture's.
std::int32_t budget(const Loaded& l, const Json& request, const char* name,
                    std::optional<std::int32_t> fallback, const model::Agent& agent) {
    const Json* value = field(request, name);
    if (value == nullptr) {
        return fallback ? *fallback
                        : l.culture.budget_of(agent).value_or(dialogue::kUnlimitedBudget);
    }
    if (value->is_string() && value->get<std::string>() == "unlimited") {
        return dialogue::kUnlimitedBudget;
    }
    if (value->is_number_integer() && value->get<std::int64_t>() >= 0 &&
        value->get<std::int64_t>() < dialogue::kUnlimitedBudget) {
        return static_cast<std::int32_t>(value->get<std::int64_t>());
    }
    throw RequestError{"budget",
                       fmt::format("\"{}\" must be an integer >= 0 or \"unlimited\"", name)};
}

bool flag(const Json& request, const char* name) {
    const Json* t = field(request, name);
    return t != nullptr && t->is_boolean() && t->get<bool>();
}

// The moves one by one for a reader stepping through them: each move's node, its line of the
// explanation and the spend and disclosures so far.
Json steps_of(const model::Culture& culture, const explain::Transcript& t) {
    Json steps = Json::array();
    std::array<std::int32_t, 2> spent{};
    for (const explain::Move& m : t.moves) {
        const auto who = static_cast<std::size_t>(dialogue::role_index(m.player));
        spent[who] += m.cost;
        Json disclosed = Json::array();
        for (model::FeatureId f : m.disclosed) {
            disclosed.push_back(culture.features[f].name);
        }
        steps.push_back({{"node", m.node},
                         {"player", std::string(model::role_name(m.player))},
                         {"cost", m.cost},
                         {"disclosed", disclosed},
                         {"spent", {{"pro", spent[0]}, {"opp", spent[1]}}},
                         {"text", explain::explain_move(culture, t, m, spent[who])}});
    }
    return steps;
}

} // namespace

model::Agent agent(Loaded& l, const Json& request, const char* role) {
    const std::string spec = string_field(request, role, true);
    agents::Parsed<model::Agent> parsed =
        agents::parse_agent_spec(l.culture, spec, l.culture.agents);
    if (auto* error = std::get_if<agents::SpecError>(&parsed)) {
        throw RequestError{"agent", fmt::format("\"{}\": {}", role, error->message)};
    }
    return std::get<model::Agent>(std::move(parsed));
}

const dialogue::Strategy& strategy(Loaded& l, const std::string& name) {
    if (auto it = l.strategies.find(name); it != l.strategies.end()) {
        return *it->second;
    }
    std::unique_ptr<dialogue::Strategy> made = dialogue::make_strategy(name, l.tables);
    if (!made) {
        throw RequestError{"strategy", dialogue::unknown_strategy_message(name)};
    }
    const dialogue::Strategy& out = *made;
    l.strategies.emplace(name, std::move(made));
    return out;
}

dialogue::NodeId opening(const Loaded& l, const Json& request) {
    std::optional<model::ArgumentId> motion;
    if (const Json* m = field(request, "motion")) {
        const std::string name = m->is_string() ? m->get<std::string>() : std::string();
        motion = l.culture.find_argument(name);
        if (!motion || !l.culture.arguments[*motion].motion) {
            throw RequestError{"request", fmt::format("\"motion\": '{}' is not a motion",
                                                      m->is_string() ? name : m->dump())};
        }
    }
    const std::optional<dialogue::NodeId> open = l.tables.opening(motion);
    if (!open) {
        throw RequestError{"request", "the culture has no motion to open a dialogue with"};
    }
    return *open;
}

Json op_compile(Server::State& s, const Json& request) {
    compiler::CompileOptions options;
    options.import_paths = s.options.import_paths;
    options.warnings = false;
    const bool has_source = field(request, "source") != nullptr;
    const bool has_file = field(request, "file") != nullptr;
    if (has_source == has_file) {
        throw RequestError{"request", "compile takes \"source\" (the text) or \"file\""};
    }
    compiler::CompileOutput out =
        has_source
            ? compiler::compile_source(string_field(request, "source", true),
                                       string_field(request, "name", false, "<serve>"), options)
            : compiler::compile_file(string_field(request, "file", true), options);
    if (!out.ok()) {
        throw RequestError{"compile", out.render(false)};
    }
    Json answer = s.load(std::move(*out.culture));
    s.loaded->verifier_sources = std::move(out.verifier_sources);
    return answer;
}

Json op_play(Server::State& s, const Json& request) {
    Loaded& l = s.culture();
    const model::Agent pro = agent(l, request, "pro");
    const model::Agent opp = agent(l, request, "opp");
    const std::string both = string_field(request, "strategy", false, "defensive");
    const std::string pro_name = string_field(request, "pro_strategy", false, both);
    const std::string opp_name = string_field(request, "opp_strategy", false, both);
    const dialogue::Strategy& pro_strategy = strategy(l, pro_name);
    const dialogue::Strategy& opp_strategy = strategy(l, opp_name);
    std::optional<std::int32_t> shared;
    if (field(request, "budget") != nullptr) {
        shared = budget(l, request, "budget", std::nullopt, pro);
    }
    const std::int32_t pro_budget = budget(l, request, "pro_budget", shared, pro);
    const std::int32_t opp_budget = budget(l, request, "opp_budget", shared, opp);
    dialogue::DialogueConfig config;
    if (const Json* seed = field(request, "seed")) {
        if (!seed->is_number_unsigned()) {
            throw RequestError{"request", "\"seed\" must be an integer >= 0"};
        }
        config.seed = seed->get<std::uint64_t>();
    }
    const dialogue::NodeId open = opening(l, request);
    config.motion = l.culture.nodes[open].argument;
    dialogue::Dialogue d(l.tables, dialogue::make_player(pro, pro_budget, &pro_strategy),
                         dialogue::make_player(opp, opp_budget, &opp_strategy), config);
    d.run();
    const std::optional<model::Role> winner = d.winner();
    Json out = {{"winner", winner ? std::string(model::role_name(*winner)) : "none"},
                {"moves", d.moves().size()}};
    const bool transcript = flag(request, "transcript");
    const bool explained = flag(request, "explain");
    if (transcript || explained) {
        const explain::Transcript t =
            explain::transcript_of(d, explain::explain_player(pro, pro_budget, pro_name),
                                   explain::explain_player(opp, opp_budget, opp_name));
        if (transcript) {
            out["transcript"] = explain::to_json(l.culture, t);
        }
        if (explained) { // what `culture play` prints, whole and move by move
            out["explanation"] = explain::explain_players(t) + explain::explain(l.culture, t);
            out["steps"] = steps_of(l.culture, t);
            out["end"] = explain::explain_end(l.culture, t);
        }
    }
    return out;
}

// omega and its witness, the argument that decides it (`culture table`'s `by`, the expanded node
// as `by_node`; both null when no single node decides), into `row`.
static void add_decision(const Loaded& l, const dialogue::Decision& d, Json& row) {
    row["omega"] = std::string(model::role_name(d.winner));
    if (d.witness) {
        row["by"] = l.culture.arguments[l.culture.nodes[*d.witness].argument].name;
        row["by_node"] = l.culture.node_name(*d.witness);
    } else {
        row["by"] = nullptr;
        row["by_node"] = nullptr;
    }
}

Json op_omega(Server::State& s, const Json& request) {
    Loaded& l = s.culture();
    const model::Agent pro = agent(l, request, "pro");
    const model::Agent opp = agent(l, request, "opp");
    const dialogue::NodeId open = opening(l, request);
    Json out = Json::object();
    add_decision(l, l.oracle.decide(pro.values, opp.values, open), out);
    return out;
}

// omega with its witness and a dialogue for every ordered pair of the culture's agents.
Json op_table(Server::State& s, const Json& request) {
    Loaded& l = s.culture();
    const std::string name = string_field(request, "strategy", false, "defensive");
    const dialogue::Strategy& st = strategy(l, name);
    const dialogue::NodeId open = opening(l, request);
    dialogue::DialogueConfig config;
    config.motion = l.culture.nodes[open].argument;
    Json rows = Json::array();
    for (const model::Agent& pro : l.culture.agents) {
        for (const model::Agent& opp : l.culture.agents) {
            if (&pro == &opp) {
                continue;
            }
            const std::int32_t pb = budget(l, request, "budget", std::nullopt, pro);
            const std::int32_t ob = budget(l, request, "budget", std::nullopt, opp);
            dialogue::Dialogue d(l.tables, dialogue::make_player(pro, pb, &st),
                                 dialogue::make_player(opp, ob, &st), config);
            d.run();
            const std::optional<model::Role> winner = d.winner();
            Json row = {{"pro", pro.name}, {"opp", opp.name}};
            add_decision(l, l.oracle.decide(pro.values, opp.values, open), row);
            row["winner"] = winner ? std::string(model::role_name(*winner)) : "none";
            rows.push_back(std::move(row));
        }
    }
    return {{"strategy", name}, {"rows", rows}};
}

} // namespace culture::serve
