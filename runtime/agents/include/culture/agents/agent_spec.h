#pragma once
// Agent descriptions given by a person rather than by the culture file: feature values written
// as text ("age=60", "health=minor", "vip=true"), agents written on one line
// ("belle:age=60,health=minor") and JSON files of descriptions. Shared by `culture play` and
// the REPL so that both accept the same syntax and give the same errors. Everywhere, a feature an
// agent does not give takes the feature's `default` (as in the .culture file's agents); only a
// feature without a default must be given.
//
// One rule for a description that names an agent which already exists (an agent of the culture
// file, or one defined earlier in the REPL), whether it comes inline (`--pro belle:age=61`, the
// REPL's `agent belle age=61`) or from a JSON file (`--agents`, the REPL's `load`): it changes
// that agent. The features it gives replace the agent's values, the others (and its display name
// and budget) are kept, and the changed agent takes the old one's place, so a name stands for one
// agent. Within one description a feature is given at most once (as E043 in the language), and
// a JSON file names each agent once.

#include "culture/model/culture.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace culture::agents {

// A message for a person, naming what is wrong and the valid choices.
struct SpecError {
    std::string message;
};

// Either a value or the reason there is none.
template <class T> using Parsed = std::variant<T, SpecError>;

// Reads a value of one feature: an integer inside the domain, an enum value name, or
// true/false (also 1/0) for a bool.
Parsed<model::Value> parse_value(const model::Culture& culture, model::FeatureId feature,
                                 std::string_view text);

// Applies "feature=value" assignments to `values` (one per feature). `given` records which
// features were assigned. Unknown features and bad values are errors naming the choices.
std::optional<SpecError> apply_assignments(const model::Culture& culture,
                                           const std::vector<std::string_view>& assignments,
                                           std::vector<model::Value>& values,
                                           std::vector<bool>& given);

// Builds an agent from assignments. When `base` is given (an agent of the same name that already
// exists), unassigned features keep its values; otherwise they take their defaults, and a
// feature without a default must be assigned.
Parsed<model::Agent> make_agent(const model::Culture& culture, std::string name,
                                const std::vector<std::string_view>& assignments,
                                const model::Agent* base);

// Finds an agent by name among `pool`; the error lists the names there are.
Parsed<model::Agent> find_agent(const std::vector<model::Agent>& pool, std::string_view name);
// The agent of that name in `pool`, or nullptr.
const model::Agent* find_in_pool(const std::vector<model::Agent>& pool, std::string_view name);
// Puts `agent` into `pool`: in the place of the agent of the same name, else at the end.
void define_agent(std::vector<model::Agent>& pool, model::Agent agent);

// Reads "name" (an agent of the pool) or "name:feature=value,feature=value" (a new agent, or one
// of the pool with some values changed).
Parsed<model::Agent> parse_agent_spec(const model::Culture& culture, std::string_view spec,
                                      const std::vector<model::Agent>& pool);

// Reads a JSON document of descriptions: either an object {"belle": {"age": 60, "health":
// "minor"}, ...} or an array [{"name": "belle", "age": 60, ...}, ...]. Values are typed as the
// feature is: a JSON integer for an int feature (not "30"), true/false for a bool, a string
// naming a value for an enum. A key given twice in an object and an agent named twice are
// errors (JSON parsers usually keep the last one silently). A description naming an agent of
// `pool` changes it (the rule above); the result holds the described agents, to be put into the
// pool with define_agent.
Parsed<std::vector<model::Agent>> parse_agents_json(const model::Culture& culture,
                                                    std::string_view text,
                                                    const std::vector<model::Agent>& pool);
// The same, from a file read within the input limit (culture/io); errors name the path.
Parsed<std::vector<model::Agent>> load_agents_json(const model::Culture& culture,
                                                   const std::filesystem::path& path,
                                                   const std::vector<model::Agent>& pool);

// A valid agent name: [A-Za-z_][A-Za-z0-9_-]*.
bool is_agent_name(std::string_view name);

// The culture's feature names, comma-separated ("none" without features), for the errors of
// descriptions (inline and JSON) that name an unknown feature.
std::string feature_names(const model::Culture& culture);

} // namespace culture::agents
