// JSON files of agent descriptions, for `culture play --agents FILE` and the REPL's `load`.

#include "culture/agents/agent_spec.h"
#include "culture/base/text.h"
#include "culture/io/file.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <set>

namespace culture::agents {

namespace {

// A feature's JSON value as the text parse_value reads, if it has the feature's JSON type: an
// integer for int features (a string "30" is refused, as are 30.5 and true), a boolean for bool
// features, a string for enum features. parse_value then checks the domain.
std::variant<std::string, SpecError> feature_text(const model::Feature& feature,
                                                  const nlohmann::json& value) {
    switch (feature.kind) {
    case model::FeatureKind::Int:
        if (value.is_number_integer()) {
            return value.is_number_unsigned() ? std::to_string(value.get<std::uint64_t>())
                                              : std::to_string(value.get<std::int64_t>());
        }
        return SpecError{
            fmt::format("feature {} takes a JSON integer, not {}", feature.name, value.dump())};
    case model::FeatureKind::Bool:
        if (value.is_boolean()) {
            return std::string(value.get<bool>() ? "true" : "false");
        }
        return SpecError{
            fmt::format("feature {} takes true or false, not {}", feature.name, value.dump())};
    case model::FeatureKind::Enum:
        if (value.is_string()) {
            return value.get<std::string>();
        }
        return SpecError{fmt::format("feature {} takes a value name as a JSON string, not {}",
                                     feature.name, value.dump())};
    }
    return SpecError{"unknown feature kind"};
}

// `skip_name`: in the array form the object's "name" member is the agent's name, not a feature.
Parsed<model::Agent> agent_from_object(const model::Culture& culture, std::string name,
                                       const nlohmann::json& object, bool skip_name,
                                       const std::vector<model::Agent>& pool) {
    if (!object.is_object()) {
        return SpecError{
            fmt::format("agent {} must be an object of feature values", base::printable(name))};
    }
    std::vector<std::string> texts;
    for (const auto& [key, value] : object.items()) {
        if (skip_name && key == "name") {
            continue;
        }
        const std::optional<model::FeatureId> feature = culture.find_feature(key);
        if (!feature) {
            return SpecError{fmt::format("agent {}: unknown feature '{}' (features: {})",
                                         base::printable(name), base::printable(key),
                                         feature_names(culture))};
        }
        auto text = feature_text(culture.features[*feature], value);
        if (auto* error = std::get_if<SpecError>(&text)) {
            return SpecError{fmt::format("agent {}: {}", base::printable(name), error->message)};
        }
        texts.push_back(key + "=" + std::get<std::string>(text));
    }
    std::vector<std::string_view> views(texts.begin(), texts.end());
    const model::Agent* base = find_in_pool(pool, name);
    return make_agent(culture, std::move(name), views, base);
}

// nlohmann::json keeps the last of two equal keys; this parse callback records the first key
// that repeats within one object instead (the parser reports objects depth by depth, so a stack
// of key sets, one per open object, suffices).
struct DuplicateKeys {
    std::vector<std::set<std::string>> open;
    std::vector<std::string> path; // the keys leading to the current value
    std::optional<std::string> first;

    bool operator()(int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using Event = nlohmann::json::parse_event_t;
        switch (event) {
        case Event::object_start:
            open.emplace_back();
            break;
        case Event::object_end:
            if (!open.empty()) {
                open.pop_back();
            }
            break;
        case Event::key: {
            const std::string key = parsed.get<std::string>();
            path.resize(static_cast<std::size_t>(depth > 0 ? depth - 1 : 0));
            if (!open.empty() && !open.back().insert(key).second && !first) {
                if (depth == 1) {
                    first = fmt::format("agent {} is described twice", base::printable(key));
                } else {
                    std::string within;
                    for (const std::string& p : path) {
                        within += p.empty() ? "" : fmt::format(" {}", base::printable(p));
                    }
                    first = fmt::format("key \"{}\" given twice (in{})", base::printable(key),
                                        within.empty() ? " an element" : within);
                }
            }
            path.push_back(key);
            break;
        }
        default:
            break;
        }
        return true;
    }
};

} // namespace

Parsed<std::vector<model::Agent>> parse_agents_json(const model::Culture& culture,
                                                    std::string_view text,
                                                    const std::vector<model::Agent>& pool) {
    DuplicateKeys duplicates;
    nlohmann::json doc = nlohmann::json::parse(
        text,
        [&duplicates](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
            return duplicates(depth, event, parsed);
        },
        /*allow_exceptions=*/false);
    if (doc.is_discarded()) {
        return SpecError{"not valid JSON"};
    }
    if (duplicates.first) {
        return SpecError{*duplicates.first};
    }
    std::vector<model::Agent> agents;
    std::set<std::string> names;
    auto add = [&](Parsed<model::Agent> agent, std::string_view where) -> std::optional<SpecError> {
        if (auto* error = std::get_if<SpecError>(&agent)) {
            return SpecError{where.empty() ? error->message
                                           : fmt::format("{}: {}", where, error->message)};
        }
        model::Agent& made = std::get<model::Agent>(agent);
        if (!names.insert(made.name).second) {
            return SpecError{fmt::format("{}{}agent {} is described twice", where,
                                         where.empty() ? "" : ": ", made.name)};
        }
        agents.push_back(std::move(made));
        return std::nullopt;
    };
    if (doc.is_object()) {
        for (const auto& [name, object] : doc.items()) {
            if (auto error = add(agent_from_object(culture, name, object, false, pool), "")) {
                return *error;
            }
        }
    } else if (doc.is_array()) {
        for (std::size_t i = 0; i < doc.size(); ++i) {
            const nlohmann::json& object = doc[i];
            const std::string where = fmt::format("element {}", i);
            if (!object.is_object() || !object.contains("name") || !object["name"].is_string()) {
                return SpecError{where + ": expected an object with a \"name\" string"};
            }
            if (auto error = add(agent_from_object(culture, object["name"].get<std::string>(),
                                                   object, true, pool),
                                 where)) {
                return *error;
            }
        }
    } else {
        return SpecError{"expected an object of agents or an array of agents"};
    }
    return agents;
}

Parsed<std::vector<model::Agent>> load_agents_json(const model::Culture& culture,
                                                   const std::filesystem::path& path,
                                                   const std::vector<model::Agent>& pool) {
    auto text = io::read_file(path); // bounded: `--agents /dev/zero` stops at the input limit
    if (auto* error = std::get_if<io::Error>(&text)) {
        return SpecError{error->message};
    }
    Parsed<std::vector<model::Agent>> agents =
        parse_agents_json(culture, std::get<std::string>(text), pool);
    if (auto* error = std::get_if<SpecError>(&agents)) {
        return SpecError{fmt::format("{}: {}", path.string(), error->message)};
    }
    return agents;
}

} // namespace culture::agents
