#include "culture/explain/json.h"

#include "culture/explain/values.h"

namespace culture::explain {

namespace {

nlohmann::ordered_json player_json(const model::Culture& culture, const Player& player) {
    nlohmann::ordered_json values = nlohmann::ordered_json::object();
    for (model::FeatureId f = 0; f < culture.features.size() && f < player.agent.values.size();
         ++f) {
        const model::Feature& feature = culture.features[f];
        const model::Value v = player.agent.values[f];
        if (feature.kind == model::FeatureKind::Int) {
            values[feature.name] = v;
        } else if (feature.kind == model::FeatureKind::Bool) {
            values[feature.name] = v != 0;
        } else {
            values[feature.name] = format_value(culture, f, v);
        }
    }
    nlohmann::ordered_json out{{"name", player.agent.name}, {"values", values}};
    out["budget"] =
        player.budget ? nlohmann::ordered_json(*player.budget) : nlohmann::ordered_json(nullptr);
    out["strategy"] = player.strategy.empty() ? nlohmann::ordered_json(nullptr)
                                              : nlohmann::ordered_json(player.strategy);
    return out;
}

} // namespace

nlohmann::ordered_json to_json(const model::Culture& culture, const Transcript& transcript) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    if (transcript.end != End::Ongoing) {
        out["winner"] = model::role_name(transcript.winner);
    } else {
        out["winner"] = nullptr;
    }
    out["end"] = end_name(transcript.end);
    nlohmann::ordered_json moves = nlohmann::ordered_json::array();
    for (const Move& move : transcript.moves) {
        nlohmann::ordered_json disclosed = nlohmann::ordered_json::array();
        for (model::FeatureId f : move.disclosed) {
            disclosed.push_back(culture.features.at(f).name);
        }
        moves.push_back({{"player", model::role_name(move.player)},
                         {"arg", culture.node_name(move.node)},
                         {"cost", move.cost},
                         {"disclosed", disclosed}});
    }
    out["moves"] = moves;
    out["spent"] = {{"pro", transcript.spent(model::Role::Pro)},
                    {"opp", transcript.spent(model::Role::Opp)}};
    out["objective"] = transcript.objective
                           ? nlohmann::ordered_json(model::role_name(*transcript.objective))
                           : nlohmann::ordered_json(nullptr);
    out["fair"] = transcript.objective && transcript.end != End::Ongoing
                      ? nlohmann::ordered_json(*transcript.objective == transcript.winner)
                      : nlohmann::ordered_json(nullptr);
    nlohmann::ordered_json unaffordable = nlohmann::ordered_json::array();
    for (model::NodeId id : transcript.unaffordable) {
        unaffordable.push_back(culture.node_name(id));
    }
    out["unaffordable"] = unaffordable;
    out["culture"] = culture.name;
    out["pro"] = player_json(culture, transcript.pro);
    out["opp"] = player_json(culture, transcript.opp);
    return out;
}

} // namespace culture::explain
