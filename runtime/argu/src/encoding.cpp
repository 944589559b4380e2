#include "encoding.h"

namespace culture::argu {

namespace {

// out(x) <-> some attacker is in: shared by every base.
void add_out_definition(const Framework& af, const LabellingVars& v, SatSolver& sat,
                        std::vector<int>& clause) {
    for (NodeId x = 0; x < af.size(); ++x) {
        sat.add_clause({-v.in(x), -v.out(x)});
        for (NodeId y : af.attackers(x)) {
            sat.add_clause({-v.in(y), v.out(x)});
        }
        clause.assign(1, -v.out(x));
        for (NodeId y : af.attackers(x)) {
            clause.push_back(v.in(y));
        }
        sat.add_clause(clause);
    }
}

} // namespace

LabellingVars encode_complete(const Framework& af, SatSolver& sat) {
    const LabellingVars v{af.size()};
    sat.reserve_vars(static_cast<int>(2 * af.size()));
    std::vector<int> clause;
    add_out_definition(af, v, sat, clause);
    for (NodeId x = 0; x < af.size(); ++x) {
        // in(x) -> out(y) for each attacker y, and (all attackers out) -> in(x).
        clause.assign(1, v.in(x));
        for (NodeId y : af.attackers(x)) {
            sat.add_clause({-v.in(x), v.out(y)});
            clause.push_back(-v.out(y));
        }
        sat.add_clause(clause);
    }
    return v;
}

LabellingVars encode_conflict_free(const Framework& af, SatSolver& sat) {
    const LabellingVars v{af.size()};
    sat.reserve_vars(static_cast<int>(2 * af.size()));
    std::vector<int> clause;
    add_out_definition(af, v, sat, clause); // with in -> not out, in(y) -> out(x) is conflict-free
    return v;
}

void add_stable_clauses(const Framework& af, const LabellingVars& v, SatSolver& sat) {
    for (NodeId x = 0; x < af.size(); ++x) {
        sat.add_clause({v.in(x), v.out(x)});
    }
}

void add_range_clauses(const Framework& af, const LabellingVars& v, SatSolver& sat) {
    sat.reserve_vars(static_cast<int>(af.size()));
    for (NodeId x = 0; x < af.size(); ++x) {
        sat.add_clause({-v.range(x), v.in(x), v.out(x)});
        sat.add_clause({v.range(x), -v.in(x)});
        sat.add_clause({v.range(x), -v.out(x)});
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
