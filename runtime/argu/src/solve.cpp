#include "culture/argu/solve.h"

#include "complete_search.h"
#include "culture/argu/grounded.h"
#include "culture/argu/workspace.h"
#include "residual.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace culture::argu {

namespace {

// A search over the whole framework with the grounded labelling given as unit clauses: they are
// implied by the encoding, but stating them saves the SAT solver from rediscovering them.
struct WholeSearch {
    Workspace ws;
    Extension grounded;
    std::unique_ptr<CompleteSearch> search;

    WholeSearch(const Framework& af, Base base, bool with_range = false) {
        grounded_labelling(af, ws);
        grounded = ws.in.to_vector();
        search = std::make_unique<CompleteSearch>(af, base, with_range);
        for (NodeId x = 0; x < af.size(); ++x) {
            if (ws.in.test(x)) {
                search->sat().add_clause({search->vars().in(x)});
            } else if (ws.out.test(x)) {
                search->sat().add_clause({search->vars().out(x)});
            }
        }
    }
};

Decision yes(std::optional<Extension> witness = std::nullopt) {
    return {true, std::move(witness)};
}
Decision no(std::optional<Extension> witness = std::nullopt) {
    return {false, std::move(witness)};
}

Decision decide_grounded(const Framework& af, Mode mode, NodeId query) {
    Workspace ws;
    grounded_labelling(af, ws);
    const bool in = ws.in.test(query);
    // The grounded extension is the one extension: it is the witness both ways.
    if (mode == Mode::Credulous) {
        return in ? yes(ws.in.to_vector()) : no();
    }
    return in ? yes() : no(ws.in.to_vector());
}

Decision decide_credulous_admissible(const Framework& af, Semantics semantics, NodeId query) {
    Workspace ws;
    Bitset all(af.size(), true);
    grounded_labelling(af, all, ws);
    if (ws.out.test(query) || af.self_attacking(query)) {
        return no();
    }
    if (!ws.in.test(query)) {
        // Decide on the undecided ancestors; the witness is then built on the whole framework.
        Residual r = undecided_ancestors(af, all, query, ws);
        CompleteSearch local(r.af);
        const int with_query = local.vars().in(r.query);
        if (!local.find(std::span(&with_query, 1))) {
            return no();
        }
    }
    WholeSearch whole(af, Base::Complete);
    const int with_query = whole.search->vars().in(query);
    std::optional<InSet> witness = whole.search->find(std::span(&with_query, 1));
    if (semantics == Semantics::Preferred) {
        witness = whole.search->grow(std::move(*witness));
    }
    return yes(std::move(witness));
}

Decision decide_sceptical_preferred(const Framework& af, NodeId query) {
    Workspace ws;
    Bitset all(af.size(), true);
    grounded_labelling(af, all, ws);
    if (ws.in.test(query)) {
        return yes();
    }
    Extension start = ws.in.to_vector();
    const std::size_t undecided = af.size() - ws.in.count() - ws.out.count();
    if (!ws.out.test(query) && !af.self_attacking(query)) {
        Residual r = undecided_ancestors(af, all, query, ws);
        std::optional<InSet> local = preferred_without(r.af, r.query);
        if (!local) {
            return yes();
        }
        for (NodeId x : *local) {
            start.push_back(r.node[x]);
        }
        if (r.node.size() == undecided) {
            // The residual is the whole undecided part: grounded + a preferred extension of it
            // is preferred in the whole framework already.
            std::sort(start.begin(), start.end());
            return no(std::move(start));
        }
    }
    if (undecided == 0) {
        return no(std::move(start)); // the grounded extension is the only complete one
    }
    // Any preferred superset of grounded + the local extension keeps the query out
    // (directionality), so growing it gives the witness. Preferred extensions are grounded plus
    // a preferred extension of the undecided part, so the growing needs only that part (725 of
    // 20,000 nodes on bench_argu's ICCMA-size framework, instead of the whole encoding).
    const Bitset grounded_in = ws.in;
    Residual part = undecided_part(af, ws);
    InSet local_start;
    for (NodeId x : start) {
        if (!grounded_in.test(x)) {
            const auto it = std::lower_bound(part.node.begin(), part.node.end(), x);
            local_start.push_back(static_cast<NodeId>(it - part.node.begin()));
        }
    }
    std::sort(local_start.begin(), local_start.end());
    CompleteSearch search(part.af);
    Extension witness = grounded_in.to_vector();
    for (NodeId x : search.grow(std::move(local_start))) {
        witness.push_back(part.node[x]);
    }
    std::sort(witness.begin(), witness.end());
    return no(std::move(witness));
}

Decision decide_stable(const Framework& af, Mode mode, NodeId query) {
    WholeSearch whole(af, Base::Stable);
    const int lit = whole.search->vars().in(query);
    if (mode == Mode::Credulous) {
        std::optional<InSet> e = whole.search->find(std::span(&lit, 1));
        return e ? yes(std::move(e)) : no();
    }
    const int not_lit = -lit;
    std::optional<InSet> e = whole.search->find(std::span(&not_lit, 1));
    return e ? no(std::move(e)) : yes();
}

// Semi-stable (base Complete) and stage (base ConflictFree): the extensions whose range is
// maximal. When a stable extension exists they are exactly the stable ones (a stable
// extension's range is everything), which one call settles; otherwise µ-toksia's CEGAR.
Decision decide_range_maximal(const Framework& af, Base base, Mode mode, NodeId query) {
    CompleteSearch search(af, base, true);
    const int lit = mode == Mode::Credulous ? search.vars().in(query) : -search.vars().in(query);
    std::optional<InSet> e;
    std::vector<int> stable = search.all_in_range();
    if (search.find(stable)) {
        stable.push_back(lit);
        e = search.find(stable);
    } else {
        e = search.maximal(lit, Objective::Range);
    }
    if (mode == Mode::Credulous) {
        return e ? yes(std::move(e)) : no();
    }
    return e ? no(std::move(e)) : yes();
}

std::optional<Extension> some_range_maximal(const Framework& af, Base base) {
    CompleteSearch search(af, base, true);
    if (std::optional<InSet> stable = search.find(search.all_in_range())) {
        return stable;
    }
    return search.maximal(0, Objective::Range);
}

Decision decide_ideal(const Framework& af, Mode mode, NodeId query) {
    Extension ideal = ideal_extension(af);
    const bool in = std::binary_search(ideal.begin(), ideal.end(), query);
    // The ideal extension is unique: it is the witness both ways.
    if (mode == Mode::Credulous) {
        return in ? yes(std::move(ideal)) : no();
    }
    return in ? yes() : no(std::move(ideal));
}

} // namespace

Decision decide(const Framework& af, Task task, NodeId query) {
    switch (task.semantics) {
    case Semantics::Grounded:
        return decide_grounded(af, task.mode, query);
    case Semantics::Admissible:
        if (task.mode == Mode::Sceptical) {
            return no(Extension{}); // the empty set is admissible and contains nothing
        }
        return decide_credulous_admissible(af, Semantics::Complete, query);
    case Semantics::SemiStable:
        return decide_range_maximal(af, Base::Complete, task.mode, query);
    case Semantics::Stage:
        return decide_range_maximal(af, Base::ConflictFree, task.mode, query);
    case Semantics::Ideal:
        return decide_ideal(af, task.mode, query);
    case Semantics::Complete:
        if (task.mode == Mode::Sceptical) {
            return decide_grounded(af, task.mode, query); // DS-CO: the grounded extension
        }
        return decide_credulous_admissible(af, Semantics::Complete, query);
    case Semantics::Preferred:
        if (task.mode == Mode::Sceptical) {
            return decide_sceptical_preferred(af, query);
        }
        return decide_credulous_admissible(af, Semantics::Preferred, query);
    case Semantics::Stable:
        return decide_stable(af, task.mode, query);
    }
    return no();
}

std::optional<Extension> some_extension(const Framework& af, Semantics semantics) {
    switch (semantics) {
    case Semantics::SemiStable:
        return some_range_maximal(af, Base::Complete);
    case Semantics::Stage:
        return some_range_maximal(af, Base::ConflictFree);
    case Semantics::Ideal:
        return ideal_extension(af);
    case Semantics::Admissible:
    case Semantics::Grounded:
    case Semantics::Complete: {
        Workspace ws;
        grounded_labelling(af, ws);
        return ws.in.to_vector();
    }
    case Semantics::Preferred: {
        WholeSearch whole(af, Base::Complete);
        return whole.search->grow(whole.grounded);
    }
    case Semantics::Stable: {
        WholeSearch whole(af, Base::Stable);
        return whole.search->find();
    }
    }
    return std::nullopt;
}

std::size_t each_extension(const Framework& af, Semantics semantics,
                           const std::function<bool(const Extension&)>& visit) {
    if (!is_supported(Task{Mode::EveryExtension, semantics})) {
        throw std::invalid_argument("no enumeration for EE-" +
                                    std::string(semantics_name(semantics)));
    }
    if (semantics == Semantics::Grounded) {
        visit(*some_extension(af, semantics));
        return 1;
    }
    WholeSearch whole(af, semantics == Semantics::Stable ? Base::Stable : Base::Complete);
    CompleteSearch& search = *whole.search;
    std::size_t count = 0;
    std::vector<int> clause;
    std::vector<char> member(af.size(), 0);
    for (std::optional<InSet> e = search.find(); e; e = search.find()) {
        if (semantics == Semantics::Preferred) {
            *e = search.grow(std::move(*e));
            search.forbid_subsets_of(*e);
        } else {
            // A complete labelling is fixed by its in-set, so forbidding this exact set is
            // enough to move on.
            clause.clear();
            for (NodeId x : *e) {
                member[x] = 1;
                clause.push_back(-search.vars().in(x));
            }
            for (NodeId x = 0; x < af.size(); ++x) {
                if (!member[x]) {
                    clause.push_back(search.vars().in(x));
                }
                member[x] = 0;
            }
            search.sat().add_clause(clause);
        }
        ++count;
        if (!visit(*e)) {
            break;
        }
    }
    return count;
}

} // namespace culture::argu
