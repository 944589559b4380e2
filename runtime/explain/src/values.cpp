#include "culture/explain/values.h"

#include <fmt/format.h>

namespace culture::explain {

std::string describe_domain(const model::Culture& culture, model::FeatureId feature) {
    const model::Feature& f = culture.features.at(feature);
    switch (f.kind) {
    case model::FeatureKind::Int:
        return fmt::format("int {}..{}", f.min, f.max);
    case model::FeatureKind::Bool:
        return "true or false";
    case model::FeatureKind::Enum: {
        std::string out = "one of ";
        for (std::size_t i = 0; i < f.values.size(); ++i) {
            out += i == 0 ? "" : ", ";
            out += f.values[i];
        }
        return out;
    }
    }
    return "?";
}

std::string format_value(const model::Culture& culture, model::FeatureId feature,
                         model::Value value) {
    const model::Feature& f = culture.features.at(feature);
    if (f.kind == model::FeatureKind::Bool) {
        return value != 0 ? "true" : "false";
    }
    if (f.kind == model::FeatureKind::Enum && value >= 0 &&
        static_cast<std::size_t>(value) < f.values.size()) {
        return f.values[static_cast<std::size_t>(value)];
    }
    return std::to_string(value);
}

std::string format_values(const model::Culture& culture, const std::vector<model::Value>& values) {
    std::string out;
    for (model::FeatureId id = 0; id < culture.features.size() && id < values.size(); ++id) {
        out += id == 0 ? "" : ", ";
        out +=
            fmt::format("{}={}", culture.features[id].name, format_value(culture, id, values[id]));
    }
    return out;
}

} // namespace culture::explain
