#include "culture/explain/json.h"

#include "culture/explain/values.h"

namespace culture::explain {

namespace {

nlohmann::json player_json(const model::Culture& culture, const Player& player) {
    nlohmann::json values = nlohmann::json::object();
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
    nlohmann::json out{{"name", player.agent.name}, {"values", values}};
    out["budget"] = player.budget ? nlohmann::json(*player.budget) : nlohmann::json(nullptr);
    out["strategy"] = player.strategy.empty() ? nlohmann::json(nullptr) : nlohmann::json(player.strategy);
    return out;
}

} // namespace

nlohmann::json to_json(const model::Culture& culture, const Transcript& transcript) {
    nlohmann::json out = nlohmann::json::object();
    out["culture"] = culture.name;
    if (transcript.end != End::Ongoing) {
        out["winner"] = model::role_name(transcript.winner);
    } else {
        out["winner"] = nullptr;
    }
    out["end"] = end_name(transcript.end);
    nlohmann::json moves = nlohmann::json::array();
    for (const Move& move : transcript.moves) {
        nlohmann::json disclosed = nlohmann::json::array();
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
    out["objective"] = transcript.objective ? nlohmann::json(model::role_name(*transcript.objective))
                                            : nlohmann::json(nullptr);
    out["fair"] = transcript.objective && transcript.end != End::Ongoing
                      ? nlohmann::json(*transcript.objective == transcript.winner)
                      : nlohmann::json(nullptr);
    nlohmann::json unaffordable = nlohmann::json::array();
    for (model::NodeId id : transcript.unaffordable) {
        unaffordable.push_back(culture.node_name(id));
    }
    out["unaffordable"] = unaffordable;
    out["pro"] = player_json(culture, transcript.pro);
    out["opp"] = player_json(culture, transcript.opp);
    return out;
}

} // namespace culture::explain
