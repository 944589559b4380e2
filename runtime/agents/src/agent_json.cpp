// JSON files of agent descriptions, for `culture play --agents FILE` and the REPL's `load`.

#include "culture/agents/agent_spec.h"
#include "culture/io/file.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace culture::agents {

namespace {

// A JSON scalar as the text parse_value reads.
std::optional<std::string> scalar_text(const nlohmann::json& value) {
    if (value.is_string()) {
        return value.get<std::string>();
    }
    if (value.is_boolean()) {
        return value.get<bool>() ? "true" : "false";
    }
    if (value.is_number_integer()) {
        return std::to_string(value.get<std::int64_t>());
    }
    return std::nullopt;
}

Parsed<model::Agent> agent_from_object(const model::Culture& culture, std::string name,
                                       const nlohmann::json& object, std::string_view where) {
    auto located = [&](std::string message) {
        return SpecError{where.empty() ? message : fmt::format("{}: {}", where, message)};
    };
    if (!object.is_object()) {
        return located(fmt::format("agent {} must be an object of feature values", name));
    }
    std::vector<std::string> texts;
    for (const auto& [key, value] : object.items()) {
        if (key == "name") {
            continue;
        }
        const std::optional<std::string> text = scalar_text(value);
        if (!text) {
            return located(fmt::format("agent {}: feature {} must be a number, a boolean or a "
                                       "value name, not {}",
                                       name, key, value.dump()));
        }
        texts.push_back(key + "=" + *text);
    }
    std::vector<std::string_view> views(texts.begin(), texts.end());
    Parsed<model::Agent> agent = make_agent(culture, std::move(name), views, nullptr);
    if (auto* error = std::get_if<SpecError>(&agent)) {
        return located(error->message);
    }
    return agent;
}

} // namespace

Parsed<std::vector<model::Agent>> parse_agents_json(const model::Culture& culture,
                                                    std::string_view text) {
    nlohmann::json doc = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (doc.is_discarded()) {
        return SpecError{"not valid JSON"};
    }
    std::vector<model::Agent> agents;
    auto add = [&](Parsed<model::Agent> agent) -> std::optional<SpecError> {
        if (auto* error = std::get_if<SpecError>(&agent)) {
            return *error;
        }
        agents.push_back(std::get<model::Agent>(std::move(agent)));
        return std::nullopt;
    };
    if (doc.is_object()) {
        for (const auto& [name, object] : doc.items()) {
            if (auto error = add(agent_from_object(culture, name, object, ""))) {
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
            if (auto error = add(
                    agent_from_object(culture, object["name"].get<std::string>(), object, where))) {
                return *error;
            }
        }
    } else {
        return SpecError{"expected an object of agents or an array of agents"};
    }
    return agents;
}

Parsed<std::vector<model::Agent>> load_agents_json(const model::Culture& culture,
                                                   const std::filesystem::path& path) {
    auto text = io::read_file(path); // bounded: `--agents /dev/zero` stops at the input limit
    if (auto* error = std::get_if<io::Error>(&text)) {
        return SpecError{error->message};
    }
    Parsed<std::vector<model::Agent>> agents =
        parse_agents_json(culture, std::get<std::string>(text));
    if (auto* error = std::get_if<SpecError>(&agents)) {
        return SpecError{fmt::format("{}: {}", path.string(), error->message)};
    }
    return agents;
}

} // namespace culture::agents
