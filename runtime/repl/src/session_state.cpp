#include "session_state.h"

#include "culture/agents/agent_spec.h"
#include "culture/base/suggest.h"

#include <charconv>
#include <fmt/format.h>

namespace culture::repl {

namespace {

template <class T, class Name> std::string list_names(const std::vector<T>& items, Name name) {
    std::string out;
    for (const T& item : items) {
        out += out.empty() ? "" : ", ";
        out += name(item);
    }
    return out.empty() ? "none" : out;
}

template <class T, class Name>
std::string nearest(std::string_view wanted, const std::vector<T>& items, Name name) {
    std::vector<std::string> names;
    for (const T& item : items) {
        names.push_back(name(item));
    }
    return base::did_you_mean(wanted, names);
}

} // namespace

SessionState::SessionState(model::Culture c)
    : culture(std::move(c)), tables(culture), framework(tables.framework()),
      agents(culture.agents) {}

const model::Agent& SessionState::agent(std::string_view name) const {
    for (const model::Agent& a : agents) {
        if (a.name == name) {
            return a;
        }
    }
    throw CommandError(
        fmt::format("unknown agent '{}' (agents: {}; define one with `agent` or "
                    "`draw`){}",
                    name, list_names(agents, [](const model::Agent& a) { return a.name; }),
                    nearest(name, agents, [](const model::Agent& a) { return a.name; })));
}

model::ArgumentId SessionState::argument(std::string_view name) const {
    if (auto id = culture.find_argument(name)) {
        return *id;
    }
    throw CommandError(fmt::format(
        "unknown argument '{}' (arguments: {}){}", name,
        list_names(culture.arguments, [](const model::Argument& a) { return a.name; }),
        nearest(name, culture.arguments, [](const model::Argument& a) { return a.name; })));
}

// "; did you mean `Older.F.pro`?" for `Older.F.pr`. The argument part is matched first:
// `Nowhere.H.pro` is near `Older.H.pro` as a whole, but Nowhere is no typo of Older.
std::string SessionState::nearest_node(std::string_view name) const {
    const std::string_view argument = name.substr(0, name.find('.'));
    std::string fixed(name);
    if (!culture.find_argument(argument)) {
        const std::optional<std::string> near = base::closest_name(argument, [&] {
            std::vector<std::string> names;
            for (const model::Argument& a : culture.arguments) {
                names.push_back(a.name);
            }
            return names;
        }());
        if (!near) {
            return {};
        }
        fixed = *near + std::string(name.substr(argument.size()));
    }
    if (culture.find_node(fixed)) {
        return "; did you mean `" + fixed + "`?";
    }
    std::vector<std::string> nodes;
    for (model::NodeId n = 0; n < culture.nodes.size(); ++n) {
        nodes.push_back(culture.node_name(n));
    }
    return base::did_you_mean(fixed, nodes);
}

model::NodeId SessionState::node(std::string_view name) const {
    if (auto id = culture.find_node(name)) {
        return *id;
    }
    // A bare number is a node id, as `expansion`, `dump --af` and i23 number them: from 1
    // (#3 or 3).
    std::string_view digits = name.substr(!name.empty() && name.front() == '#' ? 1 : 0);
    model::NodeId id = 0;
    const char* end = digits.data() + digits.size();
    auto [ptr, ec] = std::from_chars(digits.data(), end, id);
    if (!digits.empty() && ec == std::errc{} && ptr == end && id >= 1 &&
        id <= culture.nodes.size()) {
        return id - 1;
    }
    throw CommandError(fmt::format("unknown node '{}' (nodes are named like {} or by id 1..{}; "
                                   "`expansion` lists them){}",
                                   name,
                                   culture.nodes.empty() ? "Seat.H.pro" : culture.node_name(0),
                                   culture.nodes.size(), nearest_node(name)));
}

const dialogue::Strategy& SessionState::strategy(std::string_view name) {
    if (auto it = strategies.find(name); it != strategies.end()) {
        return *it->second;
    }
    std::unique_ptr<dialogue::Strategy> made = dialogue::make_strategy(name, tables);
    if (!made) {
        throw CommandError(dialogue::unknown_strategy_message(name));
    }
    const dialogue::Strategy& out = *made;
    strategies.emplace(std::string(name), std::move(made));
    return out;
}

std::int32_t SessionState::budget(std::string_view text) const {
    auto parsed = dialogue::parse_budget(text);
    if (auto* error = std::get_if<std::string>(&parsed)) {
        throw CommandError(std::move(*error));
    }
    return std::get<std::int32_t>(parsed);
}

Game& SessionState::running_game() {
    if (!game) {
        throw CommandError("no dialogue yet: start one with `start PRO OPP`");
    }
    return *game;
}

void SessionState::define_agent(model::Agent agent) {
    agents::define_agent(agents, std::move(agent));
}

void expect_words(const std::vector<std::string>& words, std::size_t min, std::size_t max,
                  std::string_view usage) {
    // words[0] is the command itself.
    const std::size_t given = words.size() - 1;
    if (given < min || given > max) {
        throw CommandError(fmt::format("usage: {}", usage));
    }
}

} // namespace culture::repl
