#include "culture/explain/explain.h"

#include "sentence.h"

#include <algorithm>
#include <fmt/format.h>

namespace culture::explain {

using detail::strip_full_stop;

namespace {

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

// "my age is 60 years and siren on: yes".
std::string disclosures(const model::Culture& culture, const model::Agent& speaker,
                        const std::vector<model::FeatureId>& features) {
    std::vector<std::string> parts;
    for (model::FeatureId f : features) {
        parts.push_back(disclosure_phrase(culture, f, speaker.values.at(f)));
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
        names.push_back(feature_label(culture.features.at(f)));
    }
    return join(names, " and ") + " disclosed";
}

// How the explanation names a player: the agent's display name, with its role when the same
// agent plays both sides ("Robotaxi (proponent)").
std::string speaker_name(const Transcript& transcript, model::Role who) {
    const std::string name = display_name(transcript.player(who).agent);
    if (name == display_name(transcript.player(model::adversary(who)).agent)) {
        return fmt::format("{} ({})", name, who == model::Role::Pro ? "proponent" : "opponent");
    }
    return name;
}

std::string spent_phrase(const Player& player, std::int32_t spent) {
    if (player.budget) {
        return fmt::format("{}/{}", spent, *player.budget);
    }
    return fmt::format("{}", spent);
}

// What a move the loser could not afford would have cost it: tau per argument, or under
// per-feature accounting the features it has not disclosed yet.
std::int32_t unaffordable_cost(const model::Culture& culture, const Transcript& transcript,
                               model::Role who, model::NodeId node) {
    if (culture.accounting == model::Accounting::PerArgument) {
        return culture.node_cost(node);
    }
    std::vector<bool> disclosed(culture.features.size(), false);
    for (const Move& m : transcript.moves) {
        if (m.player == who) {
            for (model::FeatureId f : m.disclosed) {
                disclosed[f] = true;
            }
        }
    }
    std::int32_t cost = 0;
    for (model::FeatureId f : culture.node_discloses(node)) {
        cost += disclosed[f] ? 0 : culture.features[f].cost;
    }
    return cost;
}

std::string role_phrase(model::Role r) {
    return r == model::Role::Pro ? "proponent" : "opponent";
}

} // namespace

std::string explain_move(const model::Culture& culture, const Transcript& transcript,
                         const Move& move, std::int32_t spent_after) {
    const Player& player = transcript.player(move.player);
    const std::string speaker = speaker_name(transcript, move.player);
    const model::Node& node = culture.nodes.at(move.node);
    const model::Argument& argument = culture.arguments.at(node.argument);
    std::string text;
    if (argument.motion) {
        text = fmt::format("{}.", strip_full_stop(argument.sentence));
    } else if (node.form == model::Form::Hypothesis) {
        text = hypothesis_sentence(argument);
        if (!move.disclosed.empty()) {
            text += "; " + disclosures(culture, player.agent, move.disclosed);
        }
        text += ".";
    } else {
        text = fmt::format("{}, verified", strip_full_stop(argument.sentence));
        if (!move.disclosed.empty()) {
            text += ": " + disclosures(culture, player.agent, move.disclosed);
        }
        text += ".";
    }
    std::string line = fmt::format("{}: {}", speaker, text);
    if (!(argument.motion && move.cost == 0 && move.disclosed.empty())) {
        line +=
            fmt::format(" ({}, cost {}, {} has spent {})", disclosed_names(culture, move.disclosed),
                        move.cost, speaker, spent_phrase(player, spent_after));
    }
    return line;
}

std::string explain_end(const model::Culture& culture, const Transcript& transcript) {
    if (transcript.end == End::Ongoing) {
        const model::Role next = transcript.moves.empty()
                                     ? model::Role::Pro
                                     : model::adversary(transcript.moves.back().player);
        return fmt::format("(The dialogue goes on: {} to move.)\n", speaker_name(transcript, next));
    }
    const model::Role loser_role = model::adversary(transcript.winner);
    const Player& loser = transcript.player(loser_role);
    const std::string loser_name = speaker_name(transcript, loser_role);
    const std::string winner_name = speaker_name(transcript, transcript.winner);
    const bool same_agent = winner_name != display_name(transcript.player(transcript.winner).agent);
    std::string out;
    if (transcript.end == End::Conceded) {
        // One phrase per base argument (its hypothesis and fact say the same thing), at the
        // cheaper of their costs.
        std::vector<std::pair<std::string, std::int32_t>> options;
        for (model::NodeId id : transcript.unaffordable) {
            const std::string phrase = fmt::format(
                "\"{}\"",
                argument_phrase(culture.arguments.at(culture.nodes.at(id).argument).name));
            const std::int32_t cost = unaffordable_cost(culture, transcript, loser_role, id);
            auto same = std::find_if(options.begin(), options.end(),
                                     [&](const auto& o) { return o.first == phrase; });
            if (same == options.end()) {
                options.emplace_back(phrase, cost);
            } else {
                same->second = std::min(same->second, cost);
            }
        }
        std::vector<std::string> texts;
        for (const auto& [phrase, cost] : options) {
            texts.push_back(fmt::format("{} (cost {})", phrase, cost));
        }
        const std::string what = texts.empty() ? "more" : join(texts, " or ");
        const std::string budget = loser.budget ? fmt::format("of {}, {} spent", *loser.budget,
                                                              transcript.spent(loser_role))
                                                : std::string{};
        out += fmt::format("{} concedes: they could still argue {} but it would exceed their "
                           "privacy budget{}{} (agree to disagree).\n",
                           loser_name, what, budget.empty() ? "" : " ", budget);
    } else {
        std::string last = "the motion";
        if (!transcript.moves.empty()) {
            const model::Node& node = culture.nodes.at(transcript.moves.back().node);
            last = fmt::format("\"{}\"", argument_phrase(culture.arguments.at(node.argument).name));
        }
        out += fmt::format("{} is convinced: they have nothing left to answer {}.\n", loser_name,
                           last);
    }
    out += fmt::format("Outcome: {}{} wins, {} {} after {}.\n", winner_name,
                       same_agent ? "" : fmt::format(" ({})", role_phrase(transcript.winner)),
                       loser_name, transcript.end == End::Conceded ? "conceded" : "was convinced",
                       count_phrase(transcript.moves.size(), "move", "moves"));
    if (transcript.objective) {
        const std::string fair = speaker_name(transcript, *transcript.objective);
        if (*transcript.objective == transcript.winner) {
            out += fmt::format("Objective outcome (full information): {} should win; the dialogue "
                               "agrees.\n",
                               fair);
        } else {
            out += fmt::format("Objective outcome (full information): {} should win; the dialogue "
                               "disagrees, unfair to {}.\n",
                               fair, fair);
        }
    }
    return out;
}

std::string explain_players(const Transcript& transcript) {
    auto budget_text = [](const std::optional<std::int32_t>& b) {
        return b ? std::to_string(*b) : std::string("unlimited");
    };
    return fmt::format("{} (proponent, budget {}, {}) vs {} (opponent, budget {}, {}):\n",
                       display_name(transcript.pro.agent), budget_text(transcript.pro.budget),
                       transcript.pro.strategy, display_name(transcript.opp.agent),
                       budget_text(transcript.opp.budget), transcript.opp.strategy);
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
