// `culture dump --af`: the base culture and its alteroceptive expansion as stable text.
#include "culture/export/export.h"

#include <fmt/format.h>

namespace culture::exporter {

std::string write_af(const model::Culture& c) {
    std::string out = fmt::format("culture {}: {} arguments, {} attacks; expansion: {} nodes, "
                                  "{} attacks\n",
                                  c.name, c.arguments.size(), c.attacks.size(), c.nodes.size(),
                                  c.node_attacks.size());
    out += "base attacks:\n";
    for (const model::Attack& a : c.attacks) {
        out +=
            fmt::format("  {} -> {}\n", c.arguments[a.attacker].name, c.arguments[a.target].name);
    }
    out += c.accounting == model::Accounting::PerArgument
               ? "nodes (id, name, cost, verifier):\n"
               : "nodes (id, name, cost: its features' costs, free once disclosed, verifier):\n";
    for (model::NodeId id = 0; id < c.nodes.size(); ++id) {
        out += fmt::format("  {:>4} {:<28} cost {:>3}  {}\n", id + 1, c.node_name(id),
                           c.charged_cost(id), c.chunks.at(c.node_chunk(id)).label);
    }
    out += "node attacks:\n";
    for (const model::Attack& a : c.node_attacks) {
        out += fmt::format("  {} -> {}\n", c.node_name(a.attacker), c.node_name(a.target));
    }
    return out;
}

} // namespace culture::exporter
