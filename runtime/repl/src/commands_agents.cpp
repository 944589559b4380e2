// Commands that define and list agents: agents, agent, draw, load.

#include "commands.h"
#include "culture/agents/agent_spec.h"
#include "culture/agents/population.h"
#include "culture/explain/values.h"

#include <charconv>
#include <fmt/format.h>

namespace culture::repl {

namespace {

template <class T> T take(Parsed<T> parsed) {
    if (auto* error = std::get_if<SpecError>(&parsed)) {
        throw CommandError(error->message);
    }
    return std::get<T>(std::move(parsed));
}

void print_agent(const SessionState& s, const model::Agent& a, std::ostream& out) {
    out << fmt::format("  {:<12} {}\n", a.name, explain::format_values(s.culture, a.values));
}

} // namespace

void run_agents(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 0, 0, "agents");
    if (s.agents.empty()) {
        out << "no agents (define one with `agent` or `draw`)\n";
    }
    for (const model::Agent& a : s.agents) {
        print_agent(s, a, out);
    }
}

void run_agent(SessionState& s, const Words& words, std::ostream& out) {
    if (words.size() < 2) {
        throw CommandError("usage: agent NAME FEATURE=VALUE ...");
    }
    std::vector<std::string_view> assignments(words.begin() + 2, words.end());
    const model::Agent* base = agents::find_in_pool(s.agents, words[1]);
    if (base == nullptr && words.size() == 2) {
        // `agent NAME` alone shows an agent.
        print_agent(s, s.agent(words[1]), out);
        return;
    }
    model::Agent agent = take(agents::make_agent(s.culture, words[1], assignments, base));
    const bool replaced = base != nullptr;
    s.define_agent(agent);
    out << (replaced ? "updated" : "defined") << "\n";
    print_agent(s, agent, out);
}

void run_draw(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 1, 2, "draw NAME [SEED]");
    std::uint64_t seed = 0;
    if (words.size() == 3) {
        const std::string& text = words[2];
        auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
        if (ec != std::errc{} || ptr != text.data() + text.size()) {
            throw CommandError(fmt::format("seed '{}' is not a non-negative integer", text));
        }
    } else {
        seed = ++s.draws;
    }
    if (!agents::is_agent_name(words[1])) {
        throw CommandError(
            fmt::format("'{}' is not a valid agent name (letters, digits, _ and -)", words[1]));
    }
    // The REPL's draw SEED is agent 0 of trial 0 of a run seeded SEED (agents::agent_seed).
    model::Agent agent = take(agents::draw_agent(s.culture, words[1], seed, 0, 0));
    s.define_agent(agent);
    out << fmt::format("drew {} (seed {})\n", agent.name, seed);
    print_agent(s, agent, out);
}

void run_load(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 1, 1, "load FILE.json");
    std::vector<model::Agent> loaded =
        take(agents::load_agents_json(s.culture, words[1], s.agents));
    for (model::Agent& a : loaded) {
        print_agent(s, a, out);
        s.define_agent(std::move(a));
    }
    out << fmt::format("loaded {} agent{}\n", loaded.size(), loaded.size() == 1 ? "" : "s");
}

} // namespace culture::repl
