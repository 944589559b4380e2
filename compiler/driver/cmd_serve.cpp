// `culture serve`: a long-running JSON-lines mode for embedding (a ROS node, a game engine,
// another language) without a process per dialogue. One request object per line on standard
// input, one answer object per line on standard output, in order; the culture compiled by the
// last `compile` stays loaded with its tables, strategies and omega oracle. The protocol is in
// compiler/driver/SERVE.md. A bad request gets an error object and the server goes on; only
// the end of input (or `{"op": "quit"}`) stops it.

#include "commands.h"
#include "compile_support.h"
#include "culture/agents/agent_spec.h"
#include "culture/argu/read.h"
#include "culture/argu/solve.h"
#include "culture/argu/task.h"
#include "culture/compiler/compile.h"
#include "culture/dialogue/dialogue.h"
#include "culture/dialogue/objective.h"
#include "culture/dialogue/player.h"
#include "culture/dialogue/strategy.h"
#include "culture/explain/json.h"
#include "culture/explain/of_dialogue.h"
#include "culture/vm/verdicts.h"

#include <cstdio>
#include <fmt/format.h>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace culture::driver {

namespace {

using Json = nlohmann::ordered_json;

// Bounds: a request line (a culture's source travels inside one), and the frameworks of `solve`.
constexpr std::size_t kMaxLine = 4 << 20;
constexpr std::size_t kMaxSolveArguments = 100000;
constexpr std::size_t kMaxSolveAttacks = 1000000;
constexpr std::size_t kMaxExtensions = 10000; // EE-*: answered up to this many

// A bad request: answered as {"ok": false, "error": {"code", "message"}}.
struct RequestError {
    std::string code; // "json", "request", "compile", "agent", "strategy", "budget", "solve"
    std::string message;
};

// The loaded culture and what answering about it needs, built once per `compile`.
struct Loaded {
    explicit Loaded(model::Culture c)
        : culture(std::move(c)), tables(culture), oracle(tables), evaluator(culture) {}
    model::Culture culture;
    dialogue::DialogueTables tables; // refers to culture (Loaded never moves: held by pointer)
    dialogue::ObjectiveOracle oracle;
    vm::VerdictEvaluator evaluator;
    std::map<std::string, std::unique_ptr<dialogue::Strategy>, std::less<>> strategies;
    std::vector<dialogue::Word> verdicts; // scratch for omega
};

const Json* field(const Json& request, const char* name) {
    auto it = request.find(name);
    return it == request.end() ? nullptr : &*it;
}

std::string string_field(const Json& request, const char* name, bool required,
                         std::string fallback = {}) {
    const Json* value = field(request, name);
    if (value == nullptr) {
        if (required) {
            throw RequestError{"request", fmt::format("missing \"{}\"", name)};
        }
        return fallback;
    }
    if (!value->is_string()) {
        throw RequestError{"request", fmt::format("\"{}\" must be a string", name)};
    }
    return value->get<std::string>();
}

class Server {
  public:
    explicit Server(const Context& ctx) : ctx_(ctx) {}

    Json answer(const Json& request) {
        if (!request.is_object()) {
            throw RequestError{"request", "a request is a JSON object"};
        }
        const std::string op = string_field(request, "op", true);
        if (op == "compile") {
            return compile(request);
        }
        if (op == "play") {
            return play(request);
        }
        if (op == "omega") {
            return omega(request);
        }
        if (op == "solve") {
            return solve(request);
        }
        if (op == "table") {
            return table(request);
        }
        throw RequestError{"request",
                           fmt::format("unknown op \"{}\" (ops: compile, play, omega, solve, "
                                       "table, quit)",
                                       op)};
    }

  private:
    Json compile(const Json& request) {
        compiler::CompileOptions options;
        options.import_paths.assign(ctx_.import_paths.begin(), ctx_.import_paths.end());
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
        loaded_ = std::make_unique<Loaded>(std::move(*out.culture));
        const model::Culture& c = loaded_->culture;
        Json agents = Json::array();
        for (const model::Agent& a : c.agents) {
            agents.push_back(a.name);
        }
        Json motions = Json::array();
        for (const model::Argument& a : c.arguments) {
            if (a.motion) {
                motions.push_back(a.name);
            }
        }
        return {{"culture", c.name},       {"arguments", c.arguments.size()},
                {"nodes", c.nodes.size()}, {"attacks", c.node_attacks.size()},
                {"agents", agents},        {"motions", motions}};
    }

    Loaded& culture() {
        if (!loaded_) {
            throw RequestError{"request", "no culture is loaded: send a compile request first"};
        }
        return *loaded_;
    }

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

    // An integer >= 0, "unlimited", or absent: the agent's budget, else the culture's.
    static std::int32_t budget(const Loaded& l, const Json& request, const char* name,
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

    static dialogue::NodeId opening(const Loaded& l, const Json& request) {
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

    Json play(const Json& request) {
        Loaded& l = culture();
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
        if (const Json* t = field(request, "transcript");
            t != nullptr && t->is_boolean() && t->get<bool>()) {
            out["transcript"] = explain::to_json(
                l.culture,
                explain::transcript_of(d, explain::explain_player(pro, pro_budget, pro_name),
                                       explain::explain_player(opp, opp_budget, opp_name)));
        }
        return out;
    }

    Json omega(const Json& request) {
        Loaded& l = culture();
        const model::Agent pro = agent(l, request, "pro");
        const model::Agent opp = agent(l, request, "opp");
        const dialogue::NodeId open = opening(l, request);
        return {{"omega",
                 std::string(model::role_name(l.oracle.outcome(pro.values, opp.values, open)))}};
    }

    // omega and a defensive dialogue for every ordered pair of the culture's agents.
    Json table(const Json& request) {
        Loaded& l = culture();
        const std::string name = string_field(request, "strategy", false, "defensive");
        const dialogue::Strategy& s = strategy(l, name);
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
                dialogue::Dialogue d(l.tables, dialogue::make_player(pro, pb, &s),
                                     dialogue::make_player(opp, ob, &s), config);
                d.run();
                const std::optional<model::Role> winner = d.winner();
                rows.push_back(
                    {{"pro", pro.name},
                     {"opp", opp.name},
                     {"omega", std::string(model::role_name(
                                   l.oracle.outcome(pro.values, opp.values, open)))},
                     {"winner", winner ? std::string(model::role_name(*winner)) : "none"}});
            }
        }
        return {{"strategy", name}, {"rows", rows}};
    }

    // {"task": "DS-PR", "arguments": N, "attacks": [[1, 2], ...], "argument": K}: a framework
    // of its own (ICCMA ids from 1), independent of the loaded culture.
    Json solve(const Json& request) {
        const std::optional<argu::Task> task =
            argu::parse_task(string_field(request, "task", true));
        if (!task || !argu::is_supported(*task)) {
            throw RequestError{"solve", "\"task\": not a supported ICCMA task (DC-PR, DS-PR, "
                                        "SE-GR, ...)"};
        }
        const Json* n = field(request, "arguments");
        if (n == nullptr || !n->is_number_unsigned() || n->get<std::uint64_t>() == 0 ||
            n->get<std::uint64_t>() > kMaxSolveArguments) {
            throw RequestError{"solve", fmt::format("\"arguments\" must be an integer in 1..{}",
                                                    kMaxSolveArguments)};
        }
        const auto count = static_cast<argu::NodeId>(n->get<std::uint64_t>());
        const Json* attacks = field(request, "attacks");
        if (attacks == nullptr || !attacks->is_array() || attacks->size() > kMaxSolveAttacks) {
            throw RequestError{"solve", fmt::format("\"attacks\" must be an array of at most {} "
                                                    "[attacker, target] pairs",
                                                    kMaxSolveAttacks)};
        }
        std::string text = fmt::format("p af {}\n", count);
        for (const Json& a : *attacks) {
            if (!a.is_array() || a.size() != 2 || !a[0].is_number_unsigned() ||
                !a[1].is_number_unsigned() || a[0].get<std::uint64_t>() - 1 >= count ||
                a[1].get<std::uint64_t>() - 1 >= count) {
                throw RequestError{"solve", fmt::format("\"attacks\": {} is not a pair of ids in "
                                                        "1..{}",
                                                        a.dump(), count)};
            }
            text += fmt::format("{} {}\n", a[0].get<std::uint64_t>(), a[1].get<std::uint64_t>());
        }
        argu::ReadResult read = argu::read_framework_text(text, argu::Format::I23, "<request>");
        if (read.error) {
            throw RequestError{"solve", read.error->to_string()};
        }
        const argu::Framework& af = read.framework;
        if (task->mode == argu::Mode::EveryExtension) {
            Json all = Json::array();
            argu::each_extension(af, task->semantics, [&](const argu::Extension& ext) {
                Json members = Json::array();
                for (argu::NodeId id : ext) {
                    members.push_back(id + 1);
                }
                all.push_back(std::move(members));
                return all.size() < kMaxExtensions;
            });
            return {{"extensions", all}, {"complete", all.size() < kMaxExtensions}};
        }
        if (task->mode == argu::Mode::SomeExtension) {
            const std::optional<argu::Extension> ext = argu::some_extension(af, task->semantics);
            Json members = Json::array();
            if (ext) {
                for (argu::NodeId id : *ext) {
                    members.push_back(id + 1);
                }
            }
            return {{"extension", ext ? members : Json(nullptr)}};
        }
        const Json* query = field(request, "argument");
        if (query == nullptr || !query->is_number_unsigned() ||
            query->get<std::uint64_t>() - 1 >= count) {
            throw RequestError{"solve", fmt::format("\"argument\" must be an id in 1..{}", count)};
        }
        const argu::Decision d =
            argu::decide(af, *task, static_cast<argu::NodeId>(query->get<std::uint64_t>() - 1));
        return {{"accepted", d.accepted}};
    }

    const Context& ctx_;
    std::unique_ptr<Loaded> loaded_;
};

Json error_answer(const Json& id, const RequestError& e) {
    return {{"id", id}, {"ok", false}, {"error", {{"code", e.code}, {"message", e.message}}}};
}

int run_serve(const Context& ctx) {
    Server server(ctx);
    std::string line;
    std::size_t line_number = 0;
    for (;;) {
        line.clear();
        bool too_long = false;
        int c = 0;
        while ((c = std::getchar()) != EOF && c != '\n') {
            if (line.size() < kMaxLine) {
                line.push_back(static_cast<char>(c));
            } else {
                too_long = true; // read to the end of the line, keep nothing more
            }
        }
        if (c == EOF && line.empty()) {
            return 0;
        }
        ++line_number;
        Json id = nullptr;
        Json out;
        try {
            if (too_long) {
                throw RequestError{
                    "request", fmt::format("line {}: longer than {} bytes", line_number, kMaxLine)};
            }
            Json request = Json::parse(line, nullptr, false);
            if (request.is_discarded()) {
                throw RequestError{"json", fmt::format("line {}: not JSON", line_number)};
            }
            if (request.is_object()) {
                if (const Json* given = field(request, "id")) {
                    id = *given;
                }
                if (field(request, "op") != nullptr && request["op"] == "quit") {
                    fmt::print("{}\n", Json{{"id", id}, {"ok", true}}.dump());
                    std::fflush(stdout);
                    return 0;
                }
            }
            out = server.answer(request);
            Json framed = {{"id", id}, {"ok", true}};
            framed.update(out);
            out = std::move(framed);
        } catch (const RequestError& e) {
            out = error_answer(id, e);
        } catch (const std::exception& e) {
            // Whatever a request makes throw (a culture too large for a table, memory) is its
            // answer; the server keeps what it had loaded.
            out = error_answer(id, RequestError{"internal", e.what()});
        }
        fmt::print("{}\n", out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
        if (std::fflush(stdout) != 0) {
            return 2; // the reader went away
        }
        if (c == EOF) {
            return 0;
        }
    }
}

} // namespace

void register_serve(CLI::App& app, Context& ctx) {
    CLI::App* cmd = app.add_subcommand(
        "serve", "Answer JSON requests, one per line on stdin (compile, play, omega, solve, "
                 "table), one JSON answer per line, the culture kept loaded");
    cmd->footer("The protocol: compiler/driver/SERVE.md");
    add_import_option(cmd, ctx);
    cmd->callback([&ctx] { ctx.exit_code = run_serve(ctx); });
}

} // namespace culture::driver
