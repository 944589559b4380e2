#pragma once
// Feature values as a person writes them ("60", "minor", "true") and feature domains as a person
// reads them ("int 0..120", "one of healthy, minor, chronic, serious").

#include "culture/model/culture.h"

#include <string>
#include <vector>

namespace culture::explain {

std::string format_value(const model::Culture& culture, model::FeatureId feature,
                         model::Value value);
// "age=60, health=minor".
std::string format_values(const model::Culture& culture, const std::vector<model::Value>& values);
std::string describe_domain(const model::Culture& culture, model::FeatureId feature);

} // namespace culture::explain
