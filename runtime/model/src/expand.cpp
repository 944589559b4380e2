#include "culture/model/expand.h"

#include <algorithm>

namespace culture::model {

namespace {

struct NodeIds {
    NodeId h[2]{}; // hypothesis, by role
    NodeId f[2]{}; // fact, by role (motions have none)
    bool motion = false;
};

} // namespace

void expand(Culture& culture) {
    culture.nodes.clear();
    culture.node_attacks.clear();
    std::vector<NodeIds> ids(culture.arguments.size());
    for (ArgumentId a = 0; a < culture.arguments.size(); ++a) {
        ids[a].motion = culture.arguments[a].motion;
        for (Role r : {Role::Pro, Role::Opp}) {
            ids[a].h[static_cast<int>(r)] = static_cast<NodeId>(culture.nodes.size());
            culture.nodes.push_back({a, Form::Hypothesis, r});
        }
        if (!ids[a].motion) {
            for (Role r : {Role::Pro, Role::Opp}) {
                ids[a].f[static_cast<int>(r)] = static_cast<NodeId>(culture.nodes.size());
                culture.nodes.push_back({a, Form::Fact, r});
            }
        }
    }
    auto& out = culture.node_attacks;
    for (const NodeIds& n : ids) {
        if (n.motion) {
            continue;
        }
        for (int w = 0; w < 2; ++w) {
            out.push_back({n.h[w], n.h[1 - w]}); // rule 1
            out.push_back({n.f[w], n.f[1 - w]}); // rule 2
            out.push_back({n.f[w], n.h[1 - w]}); // rule 3
        }
    }
    for (const Attack& attack : culture.attacks) {
        const NodeIds& a = ids.at(attack.attacker);
        const NodeIds& b = ids.at(attack.target);
        for (int w = 0; w < 2; ++w) {
            out.push_back({a.h[w], b.h[1 - w]}); // rule 4, onto the hypothesis
            if (!b.motion) {
                out.push_back({a.h[w], b.f[1 - w]}); // rule 4, onto the verified fact
            }
        }
    }
    auto key = [](const Attack& x) { return std::pair{x.attacker, x.target}; };
    std::sort(out.begin(), out.end(),
              [&](const Attack& x, const Attack& y) { return key(x) < key(y); });
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

} // namespace culture::model
