// The formats of the neighbours' tools: TGF (ConArg, older ICCMA solvers), GraphML (Gephi,
// networkx.read_graphml, yEd), networkx's node-link JSON (networkx.node_link_graph, D3), and the
// names side file of a comment-free i23 (PyArg and other strict ICCMA 2023 readers take `#`
// lines for attacks). Every one is in canonical order and names nodes as `culture solve` does.
#include "culture/base/text.h"
#include "culture/export/export.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace culture::exporter {

namespace {

using base::xml_text;

// What each node is, for the attribute-carrying formats (GraphML, node-link).
struct NodeFacts {
    std::string name, argument, form, role, sentence;
    std::int32_t cost = 0;
    bool motion = false;
};

NodeFacts facts_of(const model::Culture& c, model::NodeId id) {
    const model::Node& n = c.nodes[id];
    const model::Argument& a = c.arguments[n.argument];
    return {c.node_name(id),
            a.name,
            n.form == model::Form::Hypothesis ? "hypothesis" : "fact",
            std::string(model::role_name(n.role)),
            a.sentence,
            c.charged_cost(id),
            a.motion};
}

} // namespace

std::string write_i23_plain(const model::Culture& culture) {
    std::string out = fmt::format("p af {}\n", culture.nodes.size());
    for (const model::Attack& a : culture.node_attacks) {
        fmt::format_to(std::back_inserter(out), "{} {}\n", a.attacker + 1, a.target + 1);
    }
    return out;
}

std::string write_i23_names(const model::Culture& culture) {
    std::string out;
    for (model::NodeId id = 0; id < culture.nodes.size(); ++id) {
        fmt::format_to(std::back_inserter(out), "{} {}\n", id + 1, culture.node_name(id));
    }
    return out;
}

std::string write_tgf(const model::Culture& culture) {
    std::string out;
    for (model::NodeId id = 0; id < culture.nodes.size(); ++id) {
        out += culture.node_name(id) + "\n";
    }
    out += "#\n";
    for (const model::Attack& a : culture.node_attacks) {
        out += culture.node_name(a.attacker) + " " + culture.node_name(a.target) + "\n";
    }
    return out;
}

std::string write_graphml(const model::Culture& culture) {
    std::string out = R"(<?xml version="1.0" encoding="UTF-8"?>
<graphml xmlns="http://graphml.graphdrawing.org/xmlns">
  <key id="name" for="node" attr.name="name" attr.type="string"/>
  <key id="argument" for="node" attr.name="argument" attr.type="string"/>
  <key id="form" for="node" attr.name="form" attr.type="string"/>
  <key id="role" for="node" attr.name="role" attr.type="string"/>
  <key id="cost" for="node" attr.name="cost" attr.type="int"/>
  <key id="motion" for="node" attr.name="motion" attr.type="boolean"/>
  <key id="sentence" for="node" attr.name="sentence" attr.type="string"/>
)";
    out += fmt::format("  <graph id=\"{}\" edgedefault=\"directed\">\n", xml_text(culture.name));
    for (model::NodeId id = 0; id < culture.nodes.size(); ++id) {
        const NodeFacts f = facts_of(culture, id);
        out += fmt::format("    <node id=\"{}\">\n      <data key=\"name\">{}</data>\n"
                           "      <data key=\"argument\">{}</data>\n"
                           "      <data key=\"form\">{}</data>\n"
                           "      <data key=\"role\">{}</data>\n"
                           "      <data key=\"cost\">{}</data>\n"
                           "      <data key=\"motion\">{}</data>\n"
                           "      <data key=\"sentence\">{}</data>\n    </node>\n",
                           xml_text(f.name), xml_text(f.name), xml_text(f.argument), f.form, f.role,
                           f.cost, f.motion ? "true" : "false", xml_text(f.sentence));
    }
    for (const model::Attack& a : culture.node_attacks) {
        out += fmt::format("    <edge source=\"{}\" target=\"{}\"/>\n",
                           xml_text(culture.node_name(a.attacker)),
                           xml_text(culture.node_name(a.target)));
    }
    return out + "  </graph>\n</graphml>\n";
}

std::string write_node_link(const model::Culture& culture) {
    nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
    for (model::NodeId id = 0; id < culture.nodes.size(); ++id) {
        const NodeFacts f = facts_of(culture, id);
        nodes.push_back({{"id", f.name},
                         {"argument", f.argument},
                         {"form", f.form},
                         {"role", f.role},
                         {"cost", f.cost},
                         {"motion", f.motion},
                         {"sentence", f.sentence}});
    }
    nlohmann::ordered_json links = nlohmann::ordered_json::array();
    for (const model::Attack& a : culture.node_attacks) {
        links.push_back(
            {{"source", culture.node_name(a.attacker)}, {"target", culture.node_name(a.target)}});
    }
    const nlohmann::ordered_json out = {{"directed", true},
                                        {"multigraph", false},
                                        {"graph", {{"name", culture.name}}},
                                        {"nodes", nodes},
                                        {"links", links}};
    return out.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

} // namespace culture::exporter
