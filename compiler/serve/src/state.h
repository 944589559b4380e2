#pragma once
// What the ops of the server share: the request helpers, the loaded culture and the open
// document, and one function per op (each file of src/ holds a family of ops).

#include "culture/compiler/compile.h"
#include "culture/dialogue/objective.h"
#include "culture/dialogue/strategy.h"
#include "culture/dialogue/tables.h"
#include "culture/lsp/document.h"
#include "culture/model/culture.h"
#include "culture/serve/server.h"
#include "culture/vm/verdicts.h"

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace culture::serve {

using Json = nlohmann::ordered_json;

// A bad request: answered as {"ok": false, "error": {"code", "message"}}.
struct RequestError {
    std::string code; // "json", "request", "compile", "agent", "strategy", "budget", "solve"
    std::string message;
};

// The loaded culture and what answering about it needs, built once per compile.
struct Loaded {
    explicit Loaded(model::Culture c)
        : culture(std::move(c)), tables(culture), oracle(tables), evaluator(culture) {}
    model::Culture culture;
    dialogue::DialogueTables tables; // refers to culture (Loaded never moves: held by pointer)
    dialogue::ObjectiveOracle oracle;
    vm::VerdictEvaluator evaluator;
    std::map<std::string, std::unique_ptr<dialogue::Strategy>, std::less<>> strategies;
    // Each verifier's source text when compiled from source here (export's "source" fields).
    std::vector<std::string> verifier_sources;
};

struct Server::State {
    explicit State(Options o) : options(std::move(o)), document(options.import_paths) {}
    Options options;
    std::unique_ptr<Loaded> loaded;
    lsp::DocumentSession document; // the text of the last check (diagnostics, hover)

    Loaded& culture(); // throws "no culture is loaded"
    // Makes `c` the loaded culture; returns what compile answers about it.
    Json load(model::Culture c);
};

// Request fields.
const Json* field(const Json& request, const char* name);
std::string string_field(const Json& request, const char* name, bool required,
                         std::string fallback = {});
// An integer field in [lo, hi], `fallback` when absent.
std::int64_t integer_field(const Json& request, const char* name, std::int64_t lo, std::int64_t hi,
                           std::int64_t fallback);

// Shared by the dialogue ops.
model::Agent agent(Loaded& l, const Json& request, const char* role);
const dialogue::Strategy& strategy(Loaded& l, const std::string& name);
// The opening node of the request's "motion" (default: the first motion).
dialogue::NodeId opening(const Loaded& l, const Json& request);

// The ops (compiler/driver/SERVE.md), by family.
Json op_compile(Server::State& s, const Json& request); // ops_culture.cpp
Json op_play(Server::State& s, const Json& request);
Json op_omega(Server::State& s, const Json& request);
Json op_table(Server::State& s, const Json& request);
Json op_solve(const Json& request);                   // ops_solve.cpp
Json op_check(Server::State& s, const Json& request); // ops_editor.cpp
Json op_hover(Server::State& s, const Json& request);
Json op_complete(Server::State& s, const Json& request);
Json op_definition(Server::State& s, const Json& request);
Json op_test(Server::State& s, const Json& request);
Json op_export(Server::State& s, const Json& request);
Json op_agents(Server::State& s, const Json& request); // ops_study.cpp
Json op_study(Server::State& s, const Json& request);
Json op_audit(Server::State& s, const Json& request);

} // namespace culture::serve
