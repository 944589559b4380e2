// Graphviz: hypotheses dashed and unfilled, verified facts filled, the motion bold with a double
// border; the proponent's side blue, the opponent's orange (the colours of the paper's figure).
// Each node is labelled with its id (as i23), its name and its sentence.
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
    std::string out = fmt::format("digraph {} {{\n  rankdir=BT;\n  node [shape=box, "
                                  "fontname=\"Helvetica\", fontsize=10];\n",
                                  dot_string(culture.name));
    for (model::NodeId id = 0; id < culture.nodes.size(); ++id) {
        const model::Node& n = culture.nodes[id];
        const model::Argument& a = culture.arguments[n.argument];
        const bool pro = n.role == model::Role::Pro;
        const bool fact = n.form == model::Form::Fact;
        // The motion bold and doubled; hypotheses dashed and unfilled; facts filled, lighter.
        const std::string style =
            a.motion ? "\"bold,filled\", peripheries=2" : (fact ? "filled" : "dashed");
        const std::string fill =
            !a.motion && !fact ? "white" : (pro ? "\"#c6dbef\"" : "\"#fdd0a2\"");
        std::string sentence = a.sentence;
        if (sentence.size() > 48) {
            sentence = sentence.substr(0, 45) + "...";
        }
        out += fmt::format(
            "  {} [label={}, style={}, fillcolor={}, color={}, tooltip={}];\n",
            dot_string(culture.node_name(id)),
            dot_string(fmt::format("{}: {}\n{}", id + 1, culture.node_name(id), sentence)), style,
            fill, pro ? "\"#1f77b4\"" : "\"#ff7f0e\"", dot_string(a.sentence));
    }
    for (const model::Attack& a : culture.node_attacks) {
        out += fmt::format("  {} -> {};\n", dot_string(culture.node_name(a.attacker)),
                           dot_string(culture.node_name(a.target)));
    }
    return out + "}\n";
}

} // namespace culture::exporter
