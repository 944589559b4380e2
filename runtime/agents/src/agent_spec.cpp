#include "culture/agents/agent_spec.h"

#include "culture/base/suggest.h"
#include "culture/base/text.h"
#include "culture/explain/values.h"

#include <charconv>
#include <fmt/format.h>

namespace culture::agents {

using explain::describe_domain;

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
        s.remove_prefix(1);
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) {
        s.remove_suffix(1);
    }
    return s;
}

std::optional<std::int64_t> parse_integer(std::string_view text) {
    std::int64_t out = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, out);
    if (ec != std::errc{} || ptr != end) {
        return std::nullopt;
    }
    return out;
}

} // namespace

bool is_agent_name(std::string_view name) {
    if (name.empty()) {
        return false;
    }
    auto alpha = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    };
    auto digit = [](char c) { return c >= '0' && c <= '9'; };
    if (!alpha(name.front())) {
        return false;
    }
    for (char c : name) {
        if (!alpha(c) && !digit(c) && c != '-') {
            return false;
        }
    }
    return true;
}

Parsed<model::Value> parse_value(const model::Culture& culture, model::FeatureId feature,
                                 std::string_view text) {
    const model::Feature& f = culture.features.at(feature);
    text = trim(text);
    auto bad = [&] {
        return SpecError{fmt::format("'{}' is not a value of feature {} (expected {})",
                                     base::printable(text), f.name,
                                     describe_domain(culture, feature))};
    };
    switch (f.kind) {
    case model::FeatureKind::Bool:
        if (text == "true" || text == "1") {
            return model::Value{1};
        }
        if (text == "false" || text == "0") {
            return model::Value{0};
        }
        return bad();
    case model::FeatureKind::Enum:
        for (std::size_t i = 0; i < f.values.size(); ++i) {
            if (f.values[i] == text) {
                return static_cast<model::Value>(i);
            }
        }
        return bad();
    case model::FeatureKind::Int: {
        const std::optional<std::int64_t> n = parse_integer(text);
        if (!n || *n < f.min || *n > f.max) {
            return bad();
        }
        return static_cast<model::Value>(*n);
    }
    }
    return bad();
}

std::optional<SpecError> apply_assignments(const model::Culture& culture,
                                           const std::vector<std::string_view>& assignments,
                                           std::vector<model::Value>& values,
                                           std::vector<bool>& given) {
    values.resize(culture.features.size(), 0);
    given.resize(culture.features.size(), false);
    // As in the language (E043): a feature is assigned at most once per description;
    // `age=60,age=61` used to keep the last value silently.
    std::vector<std::string_view> assigned(culture.features.size());
    for (std::string_view raw : assignments) {
        const std::string_view item = trim(raw);
        const std::size_t eq = item.find('=');
        if (eq == std::string_view::npos) {
            return SpecError{
                fmt::format("expected feature=value, got '{}'", base::printable(item))};
        }
        const std::string_view name = trim(item.substr(0, eq));
        const std::optional<model::FeatureId> feature = culture.find_feature(name);
        if (!feature) {
            return SpecError{fmt::format("unknown feature '{}' (features: {})",
                                         base::printable(name), feature_names(culture))};
        }
        if (!assigned[*feature].empty()) {
            return SpecError{fmt::format("feature {} assigned twice ('{}' and '{}')", name,
                                         base::printable(assigned[*feature]),
                                         base::printable(item))};
        }
        assigned[*feature] = item;
        Parsed<model::Value> value = parse_value(culture, *feature, item.substr(eq + 1));
        if (auto* error = std::get_if<SpecError>(&value)) {
            return *error;
        }
        values[*feature] = std::get<model::Value>(value);
        given[*feature] = true;
    }
    return std::nullopt;
}

Parsed<model::Agent> make_agent(const model::Culture& culture, std::string name,
                                const std::vector<std::string_view>& assignments,
                                const model::Agent* base) {
    if (!is_agent_name(name)) {
        return SpecError{fmt::format("'{}' is not a valid agent name (letters, digits, _ and -)",
                                     base::printable(name))};
    }
    model::Agent agent;
    std::vector<bool> given;
    if (base != nullptr) {
        agent = *base; // its display name and budget too: the description changes that agent
    } else {
        agent.values.resize(culture.features.size(), 0);
        given.resize(culture.features.size(), false);
        for (model::FeatureId id = 0; id < culture.features.size(); ++id) {
            if (culture.features[id].default_value) {
                agent.values[id] = *culture.features[id].default_value;
                given[id] = true;
            }
        }
    }
    agent.name = std::move(name);
    if (auto error = apply_assignments(culture, assignments, agent.values, given)) {
        return SpecError{fmt::format("agent {}: {}", agent.name, error->message)};
    }
    if (base == nullptr) {
        std::string missing;
        for (model::FeatureId id = 0; id < culture.features.size(); ++id) {
            if (!given[id]) {
                missing += missing.empty() ? "" : ", ";
                missing +=
                    fmt::format("{} ({})", culture.features[id].name, describe_domain(culture, id));
            }
        }
        if (!missing.empty()) {
            return SpecError{fmt::format("agent {}: missing value for {}", agent.name, missing)};
        }
    }
    return agent;
}

const model::Agent* find_in_pool(const std::vector<model::Agent>& pool, std::string_view name) {
    for (const model::Agent& agent : pool) {
        if (agent.name == name) {
            return &agent;
        }
    }
    return nullptr;
}

void define_agent(std::vector<model::Agent>& pool, model::Agent agent) {
    for (model::Agent& a : pool) {
        if (a.name == agent.name) {
            a = std::move(agent);
            return;
        }
    }
    pool.push_back(std::move(agent));
}

Parsed<model::Agent> find_agent(const std::vector<model::Agent>& pool, std::string_view name) {
    for (const model::Agent& agent : pool) {
        if (agent.name == name) {
            return agent;
        }
    }
    std::string names;
    std::vector<std::string> candidates;
    for (const model::Agent& agent : pool) {
        names += names.empty() ? "" : ", ";
        names += agent.name;
        candidates.push_back(agent.name);
    }
    return SpecError{fmt::format("unknown agent '{}' (agents: {}){}", name,
                                 names.empty() ? "none" : names,
                                 base::did_you_mean(name, candidates))};
}

Parsed<model::Agent> parse_agent_spec(const model::Culture& culture, std::string_view spec,
                                      const std::vector<model::Agent>& pool) {
    spec = trim(spec);
    const std::size_t colon = spec.find(':');
    if (colon == std::string_view::npos) {
        return find_agent(pool, spec);
    }
    const std::string name{trim(spec.substr(0, colon))};
    std::vector<std::string_view> assignments;
    std::string_view rest = spec.substr(colon + 1);
    while (!rest.empty()) {
        const std::size_t comma = rest.find(',');
        const std::string_view item = trim(rest.substr(0, comma));
        if (!item.empty()) {
            assignments.push_back(item);
        }
        rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    }
    return make_agent(culture, name, assignments, find_in_pool(pool, name));
}

std::string feature_names(const model::Culture& culture) {
    std::string out;
    for (const model::Feature& f : culture.features) {
        out += out.empty() ? "" : ", ";
        out += f.name;
    }
    return out.empty() ? "none" : out;
}

} // namespace culture::agents
