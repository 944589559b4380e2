// JSON: everything a tool needs to draw or audit the expanded framework without our headers.
#include "culture/export/export.h"
#include "culture/model/disassemble.h"

#include <nlohmann/json.hpp>

namespace culture::exporter {

namespace {

nlohmann::ordered_json location(const model::SourceLocation& l) {
    return {{"line", l.line}, {"column", l.column}};
}

nlohmann::ordered_json feature_names(const model::Culture& c,
                                     const std::vector<model::FeatureId>& ids) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (model::FeatureId f : ids) {
        out.push_back(c.features.at(f).name);
    }
    return out;
}

} // namespace

std::string write_json(const model::Culture& c, const std::vector<std::string>* verifier_sources) {
    nlohmann::ordered_json features = nlohmann::ordered_json::array();
    for (const model::Feature& f : c.features) {
        constexpr const char* kinds[] = {"enum", "int", "bool"};
        features.push_back({{"name", f.name},
                            {"kind", kinds[static_cast<int>(f.kind)]},
                            {"values", f.values},
                            {"min", f.min},
                            {"max", f.max},
                            {"cost", f.cost},
                            {"location", location(f.location)}});
    }
    nlohmann::ordered_json chunks = nlohmann::ordered_json::array();
    for (model::ChunkId id = 0; id < c.chunks.size(); ++id) {
        const model::Chunk& ch = c.chunks[id];
        nlohmann::ordered_json chunk = {{"id", id + 1},
                                        {"label", ch.label},
                                        {"max_stack", ch.max_stack},
                                        {"location", location(ch.location)}};
        // No text for the constant true of a missing hypothesis: nothing was written.
        if (verifier_sources != nullptr && id < verifier_sources->size() &&
            !(*verifier_sources)[id].empty()) {
            chunk["source"] = (*verifier_sources)[id];
        }
        chunk["disassembly"] = model::disassemble(c, id);
        chunks.push_back(std::move(chunk));
    }
    nlohmann::ordered_json arguments = nlohmann::ordered_json::array();
    for (model::ArgumentId id = 0; id < c.arguments.size(); ++id) {
        const model::Argument& a = c.arguments[id];
        nlohmann::ordered_json arg = {
            {"id", id + 1},
            {"name", a.name},
            {"sentence", a.sentence},
            {"motion", a.motion},
            {"hypothesis_cost", a.hypothesis_cost},
            {"hypothesis", c.chunks.at(a.hypothesis).label},
            {"hypothesis_discloses", feature_names(c, a.hypothesis_discloses)},
            {"location", location(a.location)}};
        if (!a.motion) {
            arg["fact_cost"] = a.fact_cost;
            arg["fact"] = c.chunks.at(a.fact).label;
            arg["fact_discloses"] = feature_names(c, a.fact_discloses);
        }
        arguments.push_back(std::move(arg));
    }
    nlohmann::ordered_json attacks = nlohmann::ordered_json::array();
    for (const model::Attack& a : c.attacks) {
        attacks.push_back({c.arguments.at(a.attacker).name, c.arguments.at(a.target).name});
    }
    nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
    for (model::NodeId id = 0; id < c.nodes.size(); ++id) {
        const model::Node& n = c.nodes[id];
        nodes.push_back({{"id", id + 1},
                         {"name", c.node_name(id)},
                         {"argument", c.arguments[n.argument].name},
                         {"form", n.form == model::Form::Hypothesis ? "hypothesis" : "fact"},
                         {"role", std::string(model::role_name(n.role))},
                         {"cost", c.charged_cost(id)},
                         {"sentence", c.arguments[n.argument].sentence},
                         {"verifier", c.chunks.at(c.node_chunk(id)).label},
                         {"discloses", feature_names(c, c.node_discloses(id))}});
    }
    nlohmann::ordered_json node_attacks = nlohmann::ordered_json::array();
    for (const model::Attack& a : c.node_attacks) {
        node_attacks.push_back({a.attacker + 1, a.target + 1});
    }
    nlohmann::ordered_json out = {
        {"culture", c.name},
        {"description", c.description},
        {"source", c.source_path},
        {"accounting",
         c.accounting == model::Accounting::PerArgument ? "per_argument" : "per_feature"},
        {"features", features},
        {"arguments", arguments},
        {"attacks", attacks},
        {"nodes", nodes},
        {"node_attacks", node_attacks},
        {"chunks", chunks},
        {"ids", "every id counts from 1, as i23 does; nodes in canonical order"},
    };
    if (c.default_budget) {
        out["budget"] = *c.default_budget;
    }
    // Every text the culture holds is checked UTF-8 (lexer, .cbin loader); the source path is a
    // file name, which Linux lets be any bytes: replaced rather than thrown on.
    return out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

} // namespace culture::exporter
