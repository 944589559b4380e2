#include "encoding.h"

namespace culture::argu {

LabellingVars encode_complete(const Framework& af, SatSolver& sat) {
    const LabellingVars v{af.size()};
    sat.reserve_vars(static_cast<int>(2 * af.size()));
    std::vector<int> clause;
    for (NodeId x = 0; x < af.size(); ++x) {
        sat.add_clause({-v.in(x), -v.out(x)});
        // in(x) -> out(y) and in(y) -> out(x), for each attacker y.
        for (NodeId y : af.attackers(x)) {
            sat.add_clause({-v.in(x), v.out(y)});
            sat.add_clause({-v.in(y), v.out(x)});
        }
        // (all attackers out) -> in(x)
        clause.assign(1, v.in(x));
        for (NodeId y : af.attackers(x)) {
            clause.push_back(-v.out(y));
        }
        sat.add_clause(clause);
        // out(x) -> some attacker in
        clause.assign(1, -v.out(x));
        for (NodeId y : af.attackers(x)) {
            clause.push_back(v.in(y));
        }
        sat.add_clause(clause);
    }
    return v;
}

void add_stable_clauses(const Framework& af, const LabellingVars& v, SatSolver& sat) {
    for (NodeId x = 0; x < af.size(); ++x) {
        sat.add_clause({v.in(x), v.out(x)});
    }
}

std::vector<NodeId> model_in_set(const Framework& af, const LabellingVars& v,
                                 const SatSolver& sat) {
    std::vector<NodeId> in;
    for (NodeId x = 0; x < af.size(); ++x) {
        if (sat.value(v.in(x))) {
            in.push_back(x);
        }
    }
    return in;
}

} // namespace culture::argu
