// Graphviz: hypotheses dashed, verified facts solid; the proponent's side blue, the opponent's
// orange (the colours of the paper's figure).
#include "culture/export/export.h"

#include <fmt/format.h>

namespace culture::exporter {

namespace {

std::string dot_string(std::string_view s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            out.push_back('\\');
        }
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out.push_back(c);
    }
    return out + "\"";
}

} // namespace

std::string write_dot(const model::Culture& culture) {
    std::string out = fmt::format("digraph {} {{\n  rankdir=BT;\n  node [shape=box];\n",
                                  dot_string(culture.name));
    for (model::NodeId id = 0; id < culture.nodes.size(); ++id) {
        const model::Node& n = culture.nodes[id];
        const bool pro = n.role == model::Role::Pro;
        out += fmt::format("  {} [style={}, color={}, tooltip={}];\n",
                           dot_string(culture.node_name(id)),
                           n.form == model::Form::Hypothesis ? "dashed" : "solid",
                           pro ? "\"#1f77b4\"" : "\"#ff7f0e\"",
                           dot_string(culture.arguments[n.argument].sentence));
    }
    for (const model::Attack& a : culture.node_attacks) {
        out += fmt::format("  {} -> {};\n", dot_string(culture.node_name(a.attacker)),
                           dot_string(culture.node_name(a.target)));
    }
    return out + "}\n";
}

} // namespace culture::exporter
