#include "commands.h"
#include "culture/base/suggest.h"

#include <fmt/format.h>

namespace culture::repl {

namespace {

void run_quit(SessionState&, const Words&, std::ostream&) {} // handled by Session::execute

} // namespace

const std::vector<Command>& command_table() {
    using C = Complete;
    static const std::vector<Command> table{
        {"help", "help [COMMAND]", "list the commands, or explain one", "", {C::Command}, run_help},
        {"info", "info", "the culture: name, accounting, default budget, sizes", "", {}, run_info},
        {"features",
         "features",
         "the features of a description, with domains and costs",
         "",
         {},
         run_features},
        {"arguments",
         "arguments",
         "the base arguments: sentence, costs, attacks",
         "",
         {},
         run_arguments},
        {"expansion",
         "expansion",
         "the alteroceptive expansion: nodes with ids, costs, attacks",
         "Nodes are in canonical order (runtime/SEMANTICS.md); a node can be named by its id.",
         {},
         run_expansion},
        {"attackers",
         "attackers NODE",
         "the attackers of a node, and which are legal now",
         "Outside a dialogue, lists the attackers. During one, says for each whether the player "
         "to\n"
         "move may play it now, and if not, why.",
         {C::Node},
         run_attackers},
        {"bytecode",
         "bytecode ARGUMENT [hypothesis|fact]",
         "disassemble an argument's verifiers",
         "",
         {C::Argument, C::Form},
         run_bytecode},
        {"strategies",
         "strategies",
         "the strategies `start` and `auto` can use",
         "",
         {},
         run_strategies},
        {"agents",
         "agents",
         "the agents of the culture and those defined or drawn",
         "",
         {},
         run_agents},
        {"agent",
         "agent NAME FEATURE=VALUE ...",
         "define an agent (or change one's values)",
         "A new agent needs every feature; an existing one keeps the values not given.\n"
         "Example: agent dora age=70 health=chronic",
         {C::Nothing, C::Assignment},
         run_agent},
        {"draw",
         "draw NAME [SEED]",
         "draw an agent from the culture's population",
         "Without a seed the session's draws use seeds 1, 2, 3... in order (reproducible).",
         {C::Nothing, C::Nothing},
         run_draw},
        {"load",
         "load FILE.json",
         "add the agents of a JSON file of descriptions",
         "The file is {\"name\": {\"feature\": value, ...}, ...} or [{\"name\": ..., ...}, ...].",
         {C::Nothing},
         run_load},
        {"hyp",
         "hyp ARGUMENT AGENT",
         "may AGENT raise ARGUMENT's hypothesis?",
         "Runs the hypothesis verifier, which reads only the speaker's own description.",
         {C::Argument, C::Agent},
         run_hyp},
        {"fact",
         "fact ARGUMENT SPEAKER OTHER [--from SPEAKER|full]",
         "does the verified fact hold for SPEAKER against OTHER?",
         "`--from full` (the default) uses both descriptions in full. `--from SPEAKER` uses only\n"
         "what SPEAKER knows of OTHER: in the running dialogue between them, the features OTHER\n"
         "disclosed; outside one, nothing (the answer may then be `unknown`).",
         {C::Argument, C::Agent, C::Agent, C::FactOption},
         run_fact},
        {"accept",
         "accept NODE [grounded|credulous|sceptical] [PRO OPP]",
         "is NODE accepted in the expanded framework?",
         "Grounded, credulous preferred or sceptical preferred acceptance (all three without a\n"
         "semantics). With PRO OPP, the facts and hypotheses whose verifiers fail for that pair\n"
         "are removed first (the framework the objective outcome is computed on).",
         {C::Node, C::Semantics, C::Agent, C::Agent},
         run_accept},
        {"objective",
         "objective PRO OPP",
         "who should win under full information",
         "Removes the facts and the hypotheses whose verifiers fail for the pair, then asks\n"
         "whether the motion's H.pro is sceptically accepted under preferred semantics\n"
         "(runtime/SEMANTICS.md). The witness is the argument that decides: the attacker that\n"
         "defeats the motion, or the argument that defends it (as `culture table` and the `by`\n"
         "of an expectation).",
         {C::Agent, C::Agent},
         run_objective},
        {"start",
         "start PRO OPP [budget B [B_OPP]] [strategy S [S_OPP]] [seed N]",
         "start a dialogue; the proponent opens with the motion",
         "Budgets default to the culture's `budget` (else unlimited), strategies to defensive;\n"
         "the seed (default 0) drives the random strategy.\n"
         "One value applies to both players, two give the proponent's then the opponent's.\n"
         "Example: start cadence belle budget 10 strategy defensive min_cost",
         {C::Agent, C::Agent, C::StartOption},
         run_start},
        {"moves", "moves", "the legal moves of the player to move, with costs", "", {}, run_moves},
        {"move", "move NODE", "play NODE for the player to move", "", {C::Node}, run_move},
        {"auto",
         "auto [N]",
         "let the strategies play N moves (default: to the end)",
         "",
         {C::Nothing},
         run_auto},
        {"undo", "undo [N]", "take back the last N moves (default 1)", "", {C::Nothing}, run_undo},
        {"state",
         "state",
         "the dialogue: players, budgets, spending, moves, whose turn",
         "",
         {},
         run_state},
        {"knows",
         "knows AGENT",
         "what AGENT knows of its adversary in the dialogue",
         "",
         {C::Agent},
         run_knows},
        {"explain",
         "explain",
         "the dialogue so far, as a person would tell it",
         "",
         {},
         run_explain},
        {"quit", "quit", "end the session (also `exit` or Ctrl-D)", "", {}, run_quit},
    };
    return table;
}

const Command* find_command(std::string_view name) {
    if (name == "exit") {
        name = "quit";
    }
    for (const Command& c : command_table()) {
        if (c.name == name) {
            return &c;
        }
    }
    return nullptr;
}

std::string unknown_command_message(std::string_view name) {
    std::vector<std::string> names;
    for (const Command& c : command_table()) {
        names.emplace_back(c.name);
    }
    return fmt::format("unknown command '{}' (type `help` for the list){}", name,
                       base::did_you_mean(name, names));
}

void run_help(SessionState&, const Words& words, std::ostream& out) {
    expect_words(words, 0, 1, "help [COMMAND]");
    if (words.size() == 2) {
        const Command* c = find_command(words[1]);
        if (c == nullptr) {
            throw CommandError(unknown_command_message(words[1]));
        }
        out << c->usage << "\n  " << c->summary << "\n";
        if (!c->details.empty()) {
            std::string_view details = c->details;
            while (!details.empty()) {
                const std::size_t nl = details.find('\n');
                out << "  " << details.substr(0, nl) << "\n";
                details = nl == std::string_view::npos ? "" : details.substr(nl + 1);
            }
        }
        return;
    }
    out << "Commands (`help COMMAND` for details; Tab completes commands and names):\n";
    for (const Command& c : command_table()) {
        // Long usages get the summary on a line of its own, to stay within 100 columns.
        if (c.usage.size() <= 34) {
            out << fmt::format("  {:<34} {}\n", c.usage, c.summary);
        } else {
            out << fmt::format("  {}\n  {:<34} {}\n", c.usage, "", c.summary);
        }
    }
}

} // namespace culture::repl
