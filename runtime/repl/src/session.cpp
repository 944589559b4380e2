#include "culture/repl/session.h"

#include "commands.h"
#include "culture/base/text.h"
#include "culture/dialogue/strategy.h"
#include "tokenize.h"

#include <algorithm>
#include <exception>
#include <fmt/format.h>

namespace culture::repl {

Session::Session(model::Culture culture)
    : state_(std::make_unique<SessionState>(std::move(culture))) {}
Session::~Session() = default;
Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;

std::size_t Session::error_count() const {
    return state_->errors;
}

bool Session::execute(std::string_view line, std::ostream& out) {
    const Tokens tokens = tokenize(line);
    try {
        if (tokens.error) {
            throw CommandError(*tokens.error);
        }
        if (tokens.words.empty()) {
            return true;
        }
        const Command* command = find_command(tokens.words[0]);
        if (command == nullptr) {
            throw CommandError(unknown_command_message(tokens.words[0]));
        }
        if (command->name == "quit") {
            return false;
        }
        command->run(*state_, tokens.words, out);
    } catch (const CommandError& e) {
        ++state_->errors;
        // Errors quote what the user typed or loaded: no control character reaches the terminal.
        out << "error: " << base::printable(e.what(), /*allow_newline=*/true) << "\n";
    } catch (const std::exception& e) {
        // A bug, not bad input: say so, but keep the session alive.
        ++state_->errors;
        out << "error: internal: " << base::printable(e.what(), /*allow_newline=*/true) << "\n";
    }
    return true;
}

namespace {

std::vector<std::string> candidates(const SessionState& s, Complete kind,
                                    std::string_view previous) {
    std::vector<std::string> out;
    switch (kind) {
    case Complete::Nothing:
        break;
    case Complete::Command:
        for (const Command& c : command_table()) {
            out.emplace_back(c.name);
        }
        break;
    case Complete::Agent:
        for (const model::Agent& a : s.agents) {
            out.push_back(a.name);
        }
        break;
    case Complete::Argument:
        for (const model::Argument& a : s.culture.arguments) {
            out.push_back(a.name);
        }
        break;
    case Complete::Node:
        for (model::NodeId n = 0; n < s.culture.nodes.size(); ++n) {
            out.push_back(s.culture.node_name(n));
        }
        break;
    case Complete::Strategy:
        out = dialogue::strategy_names();
        break;
    case Complete::Semantics:
        out = {"grounded", "credulous", "sceptical"};
        for (const model::Agent& a : s.agents) {
            out.push_back(a.name);
        }
        break;
    case Complete::Form:
        out = {"hypothesis", "fact"};
        break;
    case Complete::Assignment:
        for (const model::Feature& f : s.culture.features) {
            out.push_back(f.name + "=");
        }
        break;
    case Complete::StartOption:
        // After `strategy` come strategy names; otherwise the option keywords.
        if (previous == "strategy" ||
            std::find(dialogue::strategy_names().begin(), dialogue::strategy_names().end(),
                      previous) != dialogue::strategy_names().end()) {
            out = dialogue::strategy_names();
        }
        out.insert(out.end(), {"budget", "strategy", "seed"});
        break;
    case Complete::FactOption:
        out = {"--from", "full"};
        for (const model::Agent& a : s.agents) {
            out.push_back(a.name);
        }
        break;
    }
    return out;
}

} // namespace

std::vector<std::string> Session::complete(std::string_view line_to_cursor,
                                           std::string_view word) const {
    // The words before the one being completed.
    const std::string_view before =
        word.size() <= line_to_cursor.size()
            ? line_to_cursor.substr(0, line_to_cursor.size() - word.size())
            : std::string_view{};
    const std::vector<std::string> words = tokenize(before).words;
    std::vector<std::string> pool;
    if (words.empty()) {
        pool = candidates(*state_, Complete::Command, "");
    } else if (const Command* c = find_command(words[0]); c != nullptr && !c->words.empty()) {
        const std::size_t position = words.size() - 1; // index into c->words
        const Complete kind = c->words[std::min(position, c->words.size() - 1)];
        pool = candidates(*state_, kind, words.back());
    }
    std::vector<std::string> out;
    for (std::string& candidate : pool) {
        if (candidate.substr(0, word.size()) == word &&
            std::find(out.begin(), out.end(), candidate) == out.end()) {
            out.push_back(std::move(candidate));
        }
    }
    return out;
}

std::string Session::prompt() const {
    const SessionState& s = *state_;
    if (!s.game) {
        return s.culture.name + "> ";
    }
    const dialogue::Dialogue& d = *s.game->dialogue;
    return fmt::format(
        "{}[{} vs {}{}]> ", s.culture.name, s.game->pro.agent.name, s.game->opp.agent.name,
        d.ended() ? ", over" : fmt::format(", {} to move", s.game->player(d.to_move()).agent.name));
}

} // namespace culture::repl
