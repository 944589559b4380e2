// Hypothesis and fact queries: may an agent raise an argument's hypothesis, does its verified
// fact hold between two agents, under full information or from the speaker's knowledge.

#include "commands.h"
#include "culture/dialogue/knowledge.h"
#include "culture/explain/explain.h"
#include "culture/explain/values.h"
#include "culture/vm/machine.h"

#include <fmt/format.h>

namespace culture::repl {

namespace {

std::string_view truth_name(vm::Truth t) {
    switch (t) {
    case vm::Truth::True:
        return "holds";
    case vm::Truth::False:
        return "fails";
    case vm::Truth::Unknown:
        return "unknown";
    }
    return "?";
}

// "age=60, health=minor" for the given features of one agent.
std::string some_values(const model::Culture& c, const model::Agent& a,
                        const std::vector<model::FeatureId>& features) {
    std::string out;
    for (model::FeatureId f : features) {
        out += out.empty() ? "" : ", ";
        out += fmt::format("{}={}", c.features.at(f).name,
                           explain::format_value(c, f, a.values.at(f)));
    }
    return out.empty() ? "nothing" : out;
}

} // namespace

void run_hyp(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 2, 2, "hyp ARGUMENT AGENT");
    const model::ArgumentId id = s.argument(words[1]);
    const model::Agent& speaker = s.agent(words[2]);
    const model::Argument& a = s.culture.arguments[id];
    // The hypothesis reads only the speaker: the adversary is entirely unknown.
    dialogue::Knowledge nothing(s.culture.features.size());
    std::vector<vm::Slot> stack(vm::max_stack(s.culture));
    const vm::Truth t =
        vm::evaluate(s.culture, a.hypothesis, speaker.values, nothing.view(), stack);
    const std::string phrase = a.motion ? a.sentence : explain::hypothesis_sentence(a);
    switch (t) {
    case vm::Truth::True:
        out << fmt::format("yes: {} may raise {}.H (\"{}\"), disclosing {}\n", speaker.name, a.name,
                           phrase, some_values(s.culture, speaker, a.hypothesis_discloses));
        break;
    case vm::Truth::False:
        out << fmt::format("no: {} may not raise {}.H; its hypothesis fails for {}\n", speaker.name,
                           a.name, some_values(s.culture, speaker, a.hypothesis_discloses));
        break;
    case vm::Truth::Unknown:
        out << fmt::format("unknown: {}.H depends on the adversary, which it should not\n", a.name);
        break;
    }
}

void run_fact(SessionState& s, const Words& words, std::ostream& out) {
    constexpr std::string_view usage = "fact ARGUMENT SPEAKER OTHER [--from SPEAKER|full]";
    if (words.size() != 4 && words.size() != 6) {
        throw CommandError(fmt::format("usage: {}", usage));
    }
    const model::ArgumentId id = s.argument(words[1]);
    const model::Argument& a = s.culture.arguments[id];
    if (a.motion) {
        throw CommandError(fmt::format("{} is a motion: it has no verified fact", a.name));
    }
    const model::Agent& speaker = s.agent(words[2]);
    const model::Agent& other = s.agent(words[3]);
    bool full = true;
    if (words.size() == 6) {
        if (words[4] != "--from") {
            throw CommandError(fmt::format("unexpected '{}' (usage: {})", words[4], usage));
        }
        if (words[5] == speaker.name) {
            full = false;
        } else if (words[5] != "full") {
            throw CommandError(fmt::format("--from takes the speaker ({}) or `full`, not '{}'",
                                           speaker.name, words[5]));
        }
    }
    std::vector<vm::Slot> stack(vm::max_stack(s.culture));
    if (full) {
        dialogue::Knowledge everything(s.culture.features.size());
        for (model::FeatureId f = 0; f < s.culture.features.size(); ++f) {
            everything.learn(f, other.values[f]);
        }
        const vm::Truth t =
            vm::evaluate(s.culture, a.fact, speaker.values, everything.view(), stack);
        out << fmt::format("{}.F for {} against {}: {} (full information: {} has {}; {} has {})\n",
                           a.name, speaker.name, other.name, truth_name(t), speaker.name,
                           some_values(s.culture, speaker, a.fact_discloses), other.name,
                           some_values(s.culture, other, a.fact_discloses));
        return;
    }
    // From the speaker's knowledge: what the adversary disclosed in the dialogue between them.
    dialogue::Knowledge knowledge(s.culture.features.size());
    std::string source = "no dialogue between them, so nothing was disclosed";
    if (s.game) {
        const dialogue::Dialogue& d = *s.game->dialogue;
        for (model::Role r : {model::Role::Pro, model::Role::Opp}) {
            if (s.game->player(r).agent.name == speaker.name &&
                s.game->player(model::adversary(r)).agent.name == other.name) {
                knowledge = d.knowledge(r);
                source = "from the running dialogue";
            }
        }
    }
    const vm::Truth t = vm::evaluate(s.culture, a.fact, speaker.values, knowledge.view(), stack);
    std::string known, unknown;
    for (model::FeatureId f : a.fact_discloses) {
        std::string& list = knowledge.knows(f) ? known : unknown;
        list += list.empty() ? "" : ", ";
        list += knowledge.knows(f)
                    ? fmt::format("{}={}", s.culture.features[f].name,
                                  explain::format_value(s.culture, f, knowledge.value(f)))
                    : s.culture.features[f].name;
    }
    out << fmt::format("{}.F for {} against {}, from {}'s knowledge: {} ({}", a.name, speaker.name,
                       other.name, speaker.name, truth_name(t), source);
    if (!known.empty()) {
        out << fmt::format("; knows {}'s {}", other.name, known);
    }
    if (!unknown.empty()) {
        out << fmt::format("; does not know {}'s {}", other.name, unknown);
    }
    out << ")\n";
}

} // namespace culture::repl
