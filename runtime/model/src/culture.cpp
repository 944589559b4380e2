#include "culture/model/culture.h"

#include <algorithm>
#include <fmt/format.h>
#include <limits>

namespace culture::model {

std::string_view form_letter(Form f) {
    return f == Form::Hypothesis ? "H" : "F";
}
std::string_view role_name(Role r) {
    return r == Role::Pro ? "pro" : "opp";
}

std::string Culture::node_name(NodeId id) const {
    const Node& n = nodes.at(id);
    return fmt::format("{}.{}.{}", arguments.at(n.argument).name, form_letter(n.form),
                       role_name(n.role));
}

std::int32_t Culture::node_cost(NodeId id) const {
    const Node& n = nodes.at(id);
    const Argument& a = arguments.at(n.argument);
    return n.form == Form::Hypothesis ? a.hypothesis_cost : a.fact_cost;
}

std::int32_t Culture::features_cost(const std::vector<FeatureId>& disclosed) const {
    std::int64_t total = 0;
    for (FeatureId f : disclosed) {
        total += features.at(f).cost;
    }
    return static_cast<std::int32_t>(
        std::min<std::int64_t>(total, std::numeric_limits<std::int32_t>::max()));
}

std::int32_t Culture::charged_cost(NodeId id) const {
    return accounting == Accounting::PerArgument ? node_cost(id)
                                                 : features_cost(node_discloses(id));
}

ChunkId Culture::node_chunk(NodeId id) const {
    const Node& n = nodes.at(id);
    const Argument& a = arguments.at(n.argument);
    return n.form == Form::Hypothesis ? a.hypothesis : a.fact;
}

const std::vector<FeatureId>& Culture::node_discloses(NodeId id) const {
    const Node& n = nodes.at(id);
    const Argument& a = arguments.at(n.argument);
    return n.form == Form::Hypothesis ? a.hypothesis_discloses : a.fact_discloses;
}

std::optional<NodeId> Culture::find_node(std::string_view wanted) const {
    for (NodeId id = 0; id < nodes.size(); ++id) {
        if (node_name(id) == wanted) {
            return id;
        }
    }
    return std::nullopt;
}

std::optional<ArgumentId> Culture::find_argument(std::string_view wanted) const {
    for (ArgumentId id = 0; id < arguments.size(); ++id) {
        if (arguments[id].name == wanted) {
            return id;
        }
    }
    return std::nullopt;
}

std::optional<FeatureId> Culture::find_feature(std::string_view wanted) const {
    for (FeatureId id = 0; id < features.size(); ++id) {
        if (features[id].name == wanted) {
            return id;
        }
    }
    return std::nullopt;
}

std::optional<std::size_t> Culture::find_agent(std::string_view wanted) const {
    for (std::size_t i = 0; i < agents.size(); ++i) {
        if (agents[i].name == wanted) {
            return i;
        }
    }
    return std::nullopt;
}

NodeId Culture::first_node(ArgumentId id) const {
    NodeId first = 0;
    for (ArgumentId a = 0; a < id; ++a) {
        first += arguments.at(a).motion ? 2U : 4U;
    }
    return first;
}

} // namespace culture::model
