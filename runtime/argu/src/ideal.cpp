// The ideal extension in two steps. An admissible set lies in every preferred extension iff no
// admissible set attacks any of its members (if one did, the preferred extension around the
// attacker would miss that member; if none does, the set joins every preferred extension
// without conflict). So:
//   1. find the arguments attacked by some admissible set, i.e. out in some complete labelling:
//      SAT calls, each asking for a complete labelling with one more argument out;
//   2. the ideal extension is the largest admissible set among the others: start from all of
//      them and drop, until nothing changes, every member attacked by the set or with an
//      attacker the set does not attack (the largest admissible subset survives each drop).

#include "complete_search.h"
#include "culture/argu/grounded.h"
#include "culture/argu/solve.h"
#include "culture/argu/workspace.h"

namespace culture::argu {

namespace {

// Step 1: rejected[x] = 1 iff x is out in some complete labelling.
std::vector<char> rejected_somewhere(const Framework& af, const Workspace& grounded) {
    std::vector<char> rejected(af.size(), 0);
    CompleteSearch search(af);
    std::vector<int> clause;
    for (NodeId x = 0; x < af.size(); ++x) {
        if (grounded.in.test(x)) {
            search.sat().add_clause({search.vars().in(x)});
        } else if (grounded.out.test(x)) {
            search.sat().add_clause({search.vars().out(x)});
            rejected[x] = 1;
        }
    }
    for (;;) {
        clause.clear();
        for (NodeId x = 0; x < af.size(); ++x) {
            if (!rejected[x] && !grounded.in.test(x)) {
                clause.push_back(search.vars().out(x));
            }
        }
        if (clause.empty()) {
            break;
        }
        search.sat().add_clause(clause); // stronger than every earlier one: all stay valid
        if (!search.find()) {
            break;
        }
        for (NodeId x = 0; x < af.size(); ++x) {
            if (search.sat().value(search.vars().out(x))) {
                rejected[x] = 1;
            }
        }
    }
    return rejected;
}

} // namespace

Extension ideal_extension(const Framework& af) {
    Workspace ws;
    grounded_labelling(af, ws);
    if (ws.in.count() + ws.out.count() == af.size()) {
        return ws.in.to_vector(); // one complete extension: it is the ideal one
    }
    const std::vector<char> rejected = rejected_somewhere(af, ws);
    // Step 2 by counting: hits[y] = members of the set attacking y. A member goes when it is
    // hit, or when one of its attackers stops being hit.
    std::vector<char> member(af.size());
    std::vector<std::uint32_t> hits(af.size(), 0);
    for (NodeId x = 0; x < af.size(); ++x) {
        member[x] = rejected[x] ? 0 : 1;
    }
    for (NodeId x = 0; x < af.size(); ++x) {
        if (member[x]) {
            for (NodeId t : af.targets(x)) {
                ++hits[t];
            }
        }
    }
    std::vector<NodeId> drop;
    for (NodeId x = 0; x < af.size(); ++x) {
        if (!member[x]) {
            continue;
        }
        bool undefended = hits[x] > 0;
        for (NodeId y : af.attackers(x)) {
            undefended = undefended || hits[y] == 0;
        }
        if (undefended) {
            drop.push_back(x);
        }
    }
    while (!drop.empty()) {
        const NodeId x = drop.back();
        drop.pop_back();
        if (!member[x]) {
            continue;
        }
        member[x] = 0;
        for (NodeId t : af.targets(x)) {
            if (--hits[t] == 0) {
                for (NodeId u : af.targets(t)) {
                    if (member[u]) {
                        drop.push_back(u); // t now attacks u unanswered
                    }
                }
            }
        }
    }
    Extension ideal;
    for (NodeId x = 0; x < af.size(); ++x) {
        if (member[x]) {
            ideal.push_back(x);
        }
    }
    return ideal;
}

} // namespace culture::argu
