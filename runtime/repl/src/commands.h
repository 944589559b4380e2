#pragma once
// The REPL's command table: each command's name, usage, help text, what its words complete to,
// and the function that runs it. Grouped by area in commands_<area>.cpp.

#include "culture/agents/agent_spec.h"
#include "culture/explain/values.h"
#include "session_state.h"

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace culture::repl {

// The REPL speaks the vocabulary of agent descriptions and feature values.
using agents::Parsed;
using agents::SpecError;
using explain::describe_domain;
using explain::format_value;
using explain::format_values;

using Words = std::vector<std::string>; // words[0] is the command name

// What a word of a command completes to.
enum class Complete : std::uint8_t {
    Nothing,
    Command,
    Agent,
    Argument,
    Node,
    Strategy,
    Semantics,   // grounded credulous sceptical
    Form,        // hypothesis fact
    Assignment,  // feature= ...
    StartOption, // budget strategy
    FactOption,  // --from
};

struct Command {
    std::string_view name;
    std::string_view usage;
    std::string_view summary;    // one line for `help`
    std::string_view details;    // more lines for `help NAME` (may be empty)
    std::vector<Complete> words; // completion per word position; the last one repeats
    void (*run)(SessionState&, const Words&, std::ostream&);
};

const std::vector<Command>& command_table();
const Command* find_command(std::string_view name);
// "unknown command 'stat' (type `help` for the list); did you mean `state`?"
std::string unknown_command_message(std::string_view name);

// commands_culture.cpp
void run_info(SessionState&, const Words&, std::ostream&);
void run_features(SessionState&, const Words&, std::ostream&);
void run_arguments(SessionState&, const Words&, std::ostream&);
void run_expansion(SessionState&, const Words&, std::ostream&);
void run_attackers(SessionState&, const Words&, std::ostream&);
void run_bytecode(SessionState&, const Words&, std::ostream&);
void run_strategies(SessionState&, const Words&, std::ostream&);
// commands_agents.cpp
void run_agents(SessionState&, const Words&, std::ostream&);
void run_agent(SessionState&, const Words&, std::ostream&);
void run_draw(SessionState&, const Words&, std::ostream&);
void run_load(SessionState&, const Words&, std::ostream&);
// commands_verify.cpp
void run_hyp(SessionState&, const Words&, std::ostream&);
void run_fact(SessionState&, const Words&, std::ostream&);
// commands_dialogue.cpp
void run_start(SessionState&, const Words&, std::ostream&);
void run_moves(SessionState&, const Words&, std::ostream&);
void run_move(SessionState&, const Words&, std::ostream&);
void run_auto(SessionState&, const Words&, std::ostream&);
void run_undo(SessionState&, const Words&, std::ostream&);
void run_state(SessionState&, const Words&, std::ostream&);
void run_knows(SessionState&, const Words&, std::ostream&);
void run_explain(SessionState&, const Words&, std::ostream&);
// commands_accept.cpp
void run_accept(SessionState&, const Words&, std::ostream&);
void run_objective(SessionState&, const Words&, std::ostream&);
// command_table.cpp
void run_help(SessionState&, const Words&, std::ostream&);

} // namespace culture::repl
