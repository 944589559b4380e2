// culture table FILE [--draw N --seed S] [--motion M] [--csv | --json]: the full-information
// outcome (omega) of every ordered pair of the sample agents (or of N agents drawn from the
// population), with the deciding argument, the witness of dialogue::ObjectiveOracle::decide
// (the same one `culture test`'s `by` and the REPL's `objective` name).
#include "commands.h"
#include "compile_support.h"
#include "culture/agents/population.h"
#include "culture/base/error.h"
#include "culture/dialogue/objective.h"
#include "culture/explain/explain.h"
#include "strict_options.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace culture::driver {

namespace {

struct TableOptions {
    std::string file;
    std::size_t draw = 0;
    std::uint64_t seed = 1;
    std::string motion;
    bool csv = false;
    bool json = false;
};

struct Row {
    std::size_t pro = 0, opp = 0;
    model::Role winner = model::Role::Pro;
    std::optional<model::NodeId> witness;
};

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) {
        return s;
    }
    std::string out = "\"";
    for (const char c : s) {
        out += c == '"' ? "\"\"" : std::string(1, c);
    }
    return out + "\"";
}

int run_table(const TableOptions& opt, const Context& ctx) {
    std::optional<model::Culture> loaded = load_culture(opt.file, ctx);
    if (!loaded) {
        return 1;
    }
    const model::Culture& culture = *loaded;
    std::vector<model::Agent> agents = culture.agents;
    if (opt.draw > 0) {
        auto drawn = agents::draw_population(culture, opt.draw, opt.seed, 0);
        if (auto* error = std::get_if<agents::SpecError>(&drawn)) {
            throw base::Error(base::Fault::Input, error->message);
        }
        agents = std::get<std::vector<model::Agent>>(std::move(drawn));
    } else if (agents.size() < 2) {
        throw base::Error(base::Fault::Usage,
                          fmt::format("the culture has {} sample agents: a table needs two; "
                                      "draw some with --draw N",
                                      agents.size()));
    }
    std::optional<model::ArgumentId> motion;
    if (!opt.motion.empty()) {
        motion = culture.find_argument(opt.motion);
        if (!motion || !culture.arguments[*motion].motion) {
            throw base::Error(base::Fault::Usage,
                              fmt::format("--motion: '{}' is not a motion", opt.motion));
        }
    }
    dialogue::DialogueTables tables(culture);
    const std::optional<model::NodeId> opening = tables.opening(motion);
    if (!opening) {
        throw base::Error(base::Fault::Input, "the culture has no motion");
    }
    dialogue::ObjectiveOracle oracle(tables);
    std::vector<Row> rows;
    for (std::size_t p = 0; p < agents.size(); ++p) {
        for (std::size_t o = 0; o < agents.size(); ++o) {
            if (p == o) {
                continue;
            }
            const dialogue::Decision d =
                oracle.decide(agents[p].values, agents[o].values, *opening);
            rows.push_back({p, o, d.winner, d.witness});
        }
    }
    auto winner_of = [&](const Row& r) -> const model::Agent& {
        return agents[r.winner == model::Role::Pro ? r.pro : r.opp];
    };
    auto by_argument = [&](const Row& r) {
        return r.witness ? culture.arguments[culture.nodes[*r.witness].argument].name
                         : std::string();
    };
    auto by_node = [&](const Row& r) {
        return r.witness ? culture.node_name(*r.witness) : std::string();
    };
    if (opt.json) {
        nlohmann::json out;
        out["culture"] = culture.name;
        out["motion"] = culture.arguments[culture.nodes[*opening].argument].name;
        out["agents"] = nlohmann::json::array();
        for (const model::Agent& a : agents) {
            nlohmann::json values;
            for (model::FeatureId f = 0; f < culture.features.size(); ++f) {
                const model::Feature& feature = culture.features[f];
                if (feature.kind == model::FeatureKind::Int) {
                    values[feature.name] = a.values[f];
                } else if (feature.kind == model::FeatureKind::Bool) {
                    values[feature.name] = a.values[f] != 0;
                } else {
                    values[feature.name] = feature.values[static_cast<std::size_t>(a.values[f])];
                }
            }
            out["agents"].push_back({{"name", a.name}, {"values", values}});
        }
        out["pairs"] = nlohmann::json::array();
        for (const Row& r : rows) {
            nlohmann::json row = {{"pro", agents[r.pro].name},
                                  {"opp", agents[r.opp].name},
                                  {"winner", winner_of(r).name},
                                  {"winner_role", std::string(model::role_name(r.winner))}};
            row["by"] = r.witness ? nlohmann::json(by_argument(r)) : nlohmann::json(nullptr);
            row["by_node"] = r.witness ? nlohmann::json(by_node(r)) : nlohmann::json(nullptr);
            out["pairs"].push_back(std::move(row));
        }
        fmt::print("{}\n", out.dump(1));
        return 0;
    }
    if (opt.csv) {
        fmt::print("pro,opp,winner,winner_role,by,by_node\n");
        for (const Row& r : rows) {
            fmt::print("{},{},{},{},{},{}\n", csv_field(agents[r.pro].name),
                       csv_field(agents[r.opp].name), csv_field(winner_of(r).name),
                       model::role_name(r.winner), by_argument(r), by_node(r));
        }
        return 0;
    }
    std::size_t width = 3;
    for (const model::Agent& a : agents) {
        width = std::max(width, a.name.size());
    }
    fmt::print("omega (full information) of every ordered pair of {}: the winner and the "
               "argument that decides\n",
               opt.draw > 0 ? fmt::format("{} agents drawn with seed {}", opt.draw, opt.seed)
                            : std::string("the sample agents"));
    fmt::print("{:<{}}  {:<{}}  {:<{}}  {}\n", "pro", width, "opp", width, "winner", width + 6,
               "by");
    for (const Row& r : rows) {
        const std::string winner =
            fmt::format("{} ({})", winner_of(r).name, model::role_name(r.winner));
        fmt::print("{:<{}}  {:<{}}  {:<{}}  {}\n", agents[r.pro].name, width, agents[r.opp].name,
                   width, winner, width + 6,
                   r.witness ? fmt::format("{} ({})", by_argument(r), by_node(r))
                             : std::string("(nothing attacks the motion)"));
    }
    return 0;
}

} // namespace

void register_table(CLI::App& app, Context& ctx) {
    auto opt = std::make_shared<TableOptions>();
    CLI::App* cmd = app.add_subcommand(
        "table", "The full-information winner of every ordered pair of agents, with the "
                 "argument that decides (text, --csv or --json)");
    cmd->add_option("file", opt->file, "The culture (.culture or .cbin)")->required();
    add_import_option(cmd, ctx);
    cmd->add_option("--draw", opt->draw,
                    "Draw N agents from the population instead of the sample agents")
        ->check(CLI::Range(std::size_t{2}, std::size_t{1000}));
    add_integer(cmd, "--seed", opt->seed, "Seed of the drawn agents (default 1)");
    cmd->add_option("--motion", opt->motion, "The motion to dispute (default: the first)");
    auto* csv =
        cmd->add_flag("--csv", opt->csv, "Print CSV: pro,opp,winner,winner_role,by,by_node");
    cmd->add_flag("--json", opt->json, "Print JSON: the agents and every pair")->excludes(csv);
    cmd->callback([opt, &ctx] { ctx.exit_code = run_table(*opt, ctx); });
}

} // namespace culture::driver
