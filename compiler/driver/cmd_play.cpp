// `culture play FILE --pro A --opp B [--strategy S] [--budget N] [--json]`: plays one dialogue
// between two agents and prints its explanation (or JSON). Agents are named from the culture
// file or an --agents JSON file, written inline as `name:feature=value,...`, or drawn from the
// culture's population with --seed (`--pro draw`, or leave the option out).
//
// Usage errors (unknown agent, strategy or feature, a value outside a domain, a negative budget)
// name the culprit and the valid choices and exit 2.

#include "commands.h"
#include "compile_support.h"
#include "culture/agents/agent_spec.h"
#include "culture/agents/population.h"
#include "culture/dialogue/dialogue.h"
#include "culture/explain/explain.h"
#include "culture/explain/json.h"
#include "culture/explain/of_dialogue.h"
#include "culture/explain/values.h"
#include "strict_options.h"

#include <charconv>
#include <fmt/format.h>
#include <memory>

namespace culture::driver {

namespace {

struct PlayOptions {
    std::string file;
    std::string pro, opp;    // agent specs; empty or "draw": drawn from the population
    std::string agents_file; // JSON descriptions
    std::uint64_t seed = 1;
    std::string strategy = "defensive";
    std::string pro_strategy, opp_strategy;
    std::string budget, pro_budget, opp_budget; // integers >= 0 or "unlimited"
    std::string motion;
    bool json = false;
    bool quiet = false; // no compiler warnings (`culture check` reports them)
};

// A usage error: printed, exit code 2.
struct UsageError {
    std::string message;
};

std::int32_t parse_budget(const std::string& text, std::string_view option) {
    auto parsed = dialogue::parse_budget(text);
    if (auto* error = std::get_if<std::string>(&parsed)) {
        throw UsageError{fmt::format("{}: {}", option, *error)};
    }
    return std::get<std::int32_t>(parsed);
}

model::Agent resolve_agent(const model::Culture& culture, const std::string& spec,
                           std::string_view role, const std::vector<model::Agent>& pool,
                           std::uint64_t seed) {
    if (spec.empty() || spec == "draw") {
        // The proponent is agent 0 and the opponent agent 1 of trial 0 (agents::agent_seed).
        agents::Parsed<model::Agent> drawn =
            agents::draw_agent(culture, std::string(role), seed, 0, role == "pro" ? 0 : 1);
        if (auto* error = std::get_if<agents::SpecError>(&drawn)) {
            throw UsageError{error->message};
        }
        return std::get<model::Agent>(std::move(drawn));
    }
    agents::Parsed<model::Agent> agent = agents::parse_agent_spec(culture, spec, pool);
    if (auto* error = std::get_if<agents::SpecError>(&agent)) {
        throw UsageError{fmt::format("--{}: {}", role, error->message)};
    }
    return std::get<model::Agent>(std::move(agent));
}

int run_play(const PlayOptions& opt, const Context& ctx) {
    std::optional<model::Culture> loaded = load_culture(opt.file, ctx, nullptr, !opt.quiet);
    if (!loaded) {
        return 1;
    }
    const model::Culture& culture = *loaded;
    try {
        std::vector<model::Agent> pool = culture.agents;
        if (!opt.agents_file.empty()) {
            // The file's agents change the culture's of the same name (agent_spec.h's rule).
            auto agents = agents::load_agents_json(culture, opt.agents_file, pool);
            if (auto* error = std::get_if<agents::SpecError>(&agents)) {
                throw UsageError{"--agents: " + error->message};
            }
            for (model::Agent& a : std::get<std::vector<model::Agent>>(agents)) {
                agents::define_agent(pool, std::move(a));
            }
        }
        const model::Agent pro = resolve_agent(culture, opt.pro, "pro", pool, opt.seed);
        const model::Agent opp = resolve_agent(culture, opt.opp, "opp", pool, opt.seed);

        // --pro-budget, else --budget, else the agent's own `budget`, else the culture's.
        auto budget_for = [&](const model::Agent& agent, const std::string& own,
                              std::string_view option) {
            if (!own.empty()) {
                return parse_budget(own, option);
            }
            if (!opt.budget.empty()) {
                return parse_budget(opt.budget, "--budget");
            }
            return culture.budget_of(agent).value_or(dialogue::kUnlimitedBudget);
        };
        const std::int32_t pro_budget = budget_for(pro, opt.pro_budget, "--pro-budget");
        const std::int32_t opp_budget = budget_for(opp, opt.opp_budget, "--opp-budget");

        const std::string pro_name = opt.pro_strategy.empty() ? opt.strategy : opt.pro_strategy;
        const std::string opp_name = opt.opp_strategy.empty() ? opt.strategy : opt.opp_strategy;
        dialogue::DialogueTables tables(culture);
        std::unique_ptr<dialogue::Strategy> pro_strategy =
            dialogue::make_strategy(pro_name, tables);
        std::unique_ptr<dialogue::Strategy> opp_strategy =
            dialogue::make_strategy(opp_name, tables);
        for (const auto& [strategy, name] :
             {std::pair{pro_strategy.get(), pro_name}, std::pair{opp_strategy.get(), opp_name}}) {
            if (strategy == nullptr) {
                throw UsageError{dialogue::unknown_strategy_message(name)};
            }
        }

        dialogue::DialogueConfig config;
        config.seed = opt.seed;
        if (!opt.motion.empty()) {
            const std::optional<model::ArgumentId> motion = culture.find_argument(opt.motion);
            if (!motion || !culture.arguments[*motion].motion) {
                std::string motions;
                for (const model::Argument& a : culture.arguments) {
                    if (a.motion) {
                        motions += (motions.empty() ? "" : ", ") + a.name;
                    }
                }
                throw UsageError{fmt::format("--motion: '{}' is not a motion (motions: {})",
                                             opt.motion, motions)};
            }
            config.motion = motion;
        }
        if (!tables.opening(config.motion)) {
            throw UsageError{"the culture has no motion to open a dialogue with"};
        }

        dialogue::Dialogue d(tables, dialogue::make_player(pro, pro_budget, pro_strategy.get()),
                             dialogue::make_player(opp, opp_budget, opp_strategy.get()), config);
        d.run();
        const explain::Transcript transcript =
            explain::transcript_of(d, explain::explain_player(pro, pro_budget, pro_name),
                                   explain::explain_player(opp, opp_budget, opp_name));
        if (opt.json) {
            fmt::print("{}\n", explain::to_json(culture, transcript).dump());
        } else {
            fmt::print("{}", explain::explain_players(transcript));
            for (const auto& [spec, agent] :
                 {std::pair{&opt.pro, &pro}, std::pair{&opt.opp, &opp}}) {
                if (spec->empty() || *spec == "draw") {
                    fmt::print("{} was drawn from the population (seed {}): {}\n",
                               explain::display_name(*agent), opt.seed,
                               explain::format_values(culture, agent->values));
                }
            }
            fmt::print("{}", explain::explain(culture, transcript));
        }
        return 0;
    } catch (const UsageError& e) {
        fmt::print(stderr, "culture play: error: {}\n", e.message);
        return 2;
    }
}

} // namespace

void register_play(CLI::App& app, Context& ctx) {
    auto opt = std::make_shared<PlayOptions>();
    CLI::App* cmd = app.add_subcommand(
        "play", "Play one dialogue between two agents and explain it (or print it as JSON)");
    cmd->add_option("file", opt->file, "The culture (.culture or .cbin)")->required();
    add_import_option(cmd, ctx);
    cmd->add_option("--pro", opt->pro,
                    "Proponent: an agent's name, NAME:feature=value,..., or `draw` (default: "
                    "drawn from the population with --seed)");
    cmd->add_option("--opp", opt->opp, "Opponent, as --pro");
    cmd->add_option("--agents", opt->agents_file,
                    "JSON file of agent descriptions: {\"name\": {\"feature\": value, ...}, ...}");
    // Strict: CLI11 would wrap `--seed -1` to 18446744073709551615 (and NonNegativeNumber
    // printed its range as 0.000000 to 1.8e308 written out).
    add_integer(cmd, "--seed", opt->seed,
                "Seed for drawn agents and the random strategy (default 1)");
    cmd->add_option("--strategy", opt->strategy, "Both players' strategy (default defensive)");
    cmd->add_option("--pro-strategy", opt->pro_strategy, "The proponent's strategy");
    cmd->add_option("--opp-strategy", opt->opp_strategy, "The opponent's strategy");
    cmd->add_option("--budget", opt->budget,
                    "Both players' privacy budget: an integer >= 0 or `unlimited` (default: the "
                    "agent's `budget`, else the culture's, else unlimited)");
    cmd->add_option("--pro-budget", opt->pro_budget, "The proponent's budget");
    cmd->add_option("--opp-budget", opt->opp_budget, "The opponent's budget");
    cmd->add_option("--motion", opt->motion, "The motion to dispute (default: the first)");
    cmd->add_flag("--json", opt->json, "Print the dialogue as one JSON object");
    cmd->add_flag("-q,--quiet", opt->quiet,
                  "Do not print the culture's warnings (`culture check` reports them)");
    cmd->callback([opt, &ctx] { ctx.exit_code = run_play(*opt, ctx); });
}

} // namespace culture::driver
