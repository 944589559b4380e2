#include "culture/explain/explain.h"

#include "culture/explain/values.h"

#include <algorithm>
#include <fmt/format.h>

namespace culture::explain {

namespace {

std::string_view strip_full_stop(std::string_view s) {
    while (!s.empty() && (s.back() == '.' || s.back() == ' ')) {
        s.remove_suffix(1);
    }
    return s;
}

std::string join(const std::vector<std::string>& items, std::string_view last_separator) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) {
            out += i + 1 == items.size() ? last_separator : ", ";
        }
        out += items[i];
    }
    return out;
}

// "my age is 60 and my health is minor".
std::string disclosure_phrase(const model::Culture& culture, const model::Agent& speaker,
                              const std::vector<model::FeatureId>& features) {
    std::vector<std::string> parts;
    for (model::FeatureId f : features) {
        parts.push_back(fmt::format("my {} is {}", culture.features.at(f).name,
                                    format_value(culture, f, speaker.values.at(f))));
    }
    return join(parts, " and ");
}

// "age and health disclosed" / "nothing new disclosed".
std::string disclosed_names(const model::Culture& culture,
                            const std::vector<model::FeatureId>& features) {
    if (features.empty()) {
        return "nothing new disclosed";
    }
    std::vector<std::string> names;
    for (model::FeatureId f : features) {
        names.push_back(culture.features.at(f).name);
    }
    return join(names, " and ") + " disclosed";
}

std::string spent_phrase(const Player& player, std::int32_t spent) {
    if (player.budget) {
        return fmt::format("{}/{}", spent, *player.budget);
    }
    return fmt::format("{}", spent);
}

std::string role_phrase(model::Role r) { return r == model::Role::Pro ? "proponent" : "opponent"; }

} // namespace

std::string explain_move(const model::Culture& culture, const Transcript& transcript,
                         const Move& move, std::int32_t spent_after) {
    const Player& player = transcript.player(move.player);
    const std::string speaker = display_name(player.agent.name);
    const model::Node& node = culture.nodes.at(move.node);
    const model::Argument& argument = culture.arguments.at(node.argument);
    std::string text;
    if (argument.motion) {
        text = fmt::format("{}.", strip_full_stop(argument.sentence));
    } else if (node.form == model::Form::Hypothesis) {
        text = as_hypothesis(argument.sentence);
        if (!move.disclosed.empty()) {
            text += "; " + disclosure_phrase(culture, player.agent, move.disclosed);
        }
        text += ".";
    } else {
        text = fmt::format("{}, verified", strip_full_stop(argument.sentence));
        if (!move.disclosed.empty()) {
            text += ": " + disclosure_phrase(culture, player.agent, move.disclosed);
        }
        text += ".";
    }
    std::string line = fmt::format("{}: {}", speaker, text);
    if (!(argument.motion && move.cost == 0 && move.disclosed.empty())) {
        line += fmt::format(" ({}, cost {}, {} has spent {})", disclosed_names(culture, move.disclosed),
                            move.cost, speaker, spent_phrase(player, spent_after));
    }
    return line;
}

std::string explain_end(const model::Culture& culture, const Transcript& transcript) {
    if (transcript.end == End::Ongoing) {
        const model::Role next = transcript.moves.empty()
                                     ? model::Role::Pro
                                     : model::adversary(transcript.moves.back().player);
        return fmt::format("(The dialogue goes on: {} to move.)\n",
                           display_name(transcript.player(next).agent.name));
    }
    const model::Role loser_role = model::adversary(transcript.winner);
    const Player& loser = transcript.player(loser_role);
    const Player& winner = transcript.player(transcript.winner);
    const std::string loser_name = display_name(loser.agent.name);
    std::string out;
    if (transcript.end == End::Conceded) {
        // One phrase per base argument: its hypothesis and fact would say the same thing.
        std::vector<std::string> options;
        std::int32_t cheapest = 0;
        for (model::NodeId id : transcript.unaffordable) {
            const std::string phrase =
                fmt::format("\"{}\"", argument_phrase(culture.arguments.at(culture.nodes.at(id).argument).name));
            if (std::find(options.begin(), options.end(), phrase) == options.end()) {
                options.push_back(phrase);
            }
            const std::int32_t cost = culture.node_cost(id);
            cheapest = options.size() == 1 && cheapest == 0 ? cost : std::min(cheapest, cost);
        }
        const std::string what = options.empty() ? "more" : join(options, " or ");
        out += fmt::format("{} concedes: they could still argue {} but it would exceed their "
                           "privacy budget ({} spent, the cheapest costs {}) (agree to "
                           "disagree).\n",
                           loser_name, what, spent_phrase(loser, transcript.spent(loser_role)),
                           cheapest);
    } else {
        std::string last = "the motion";
        if (!transcript.moves.empty()) {
            const model::Node& node = culture.nodes.at(transcript.moves.back().node);
            last = fmt::format("\"{}\"", argument_phrase(culture.arguments.at(node.argument).name));
        }
        out += fmt::format("{} is convinced: they have nothing left to answer {}.\n", loser_name,
                           last);
    }
    out += fmt::format("Outcome: {} ({}) wins; {} {} after {} moves.\n",
                       display_name(winner.agent.name), role_phrase(transcript.winner), loser_name,
                       end_name(transcript.end), transcript.moves.size());
    if (transcript.objective) {
        const Player& fair = transcript.player(*transcript.objective);
        if (*transcript.objective == transcript.winner) {
            out += fmt::format("Objective outcome (full information): {} should win; the dialogue "
                               "agrees.\n",
                               display_name(fair.agent.name));
        } else {
            out += fmt::format("Objective outcome (full information): {} should win; the dialogue "
                               "disagrees, unfair to {}.\n",
                               display_name(fair.agent.name), display_name(fair.agent.name));
        }
    }
    return out;
}

std::string explain(const model::Culture& culture, const Transcript& transcript) {
    std::string out;
    std::int32_t spent[2] = {0, 0};
    for (const Move& move : transcript.moves) {
        std::int32_t& total = spent[move.player == model::Role::Pro ? 0 : 1];
        total += move.cost;
        out += explain_move(culture, transcript, move, total);
        out += '\n';
    }
    out += explain_end(culture, transcript);
    return out;
}

} // namespace culture::explain
