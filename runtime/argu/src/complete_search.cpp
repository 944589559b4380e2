#include "complete_search.h"

#include <algorithm>

namespace culture::argu {

CompleteSearch::CompleteSearch(const Framework& af, Base base, bool with_range)
    : af_(af), vars_(base == Base::ConflictFree ? encode_conflict_free(af, sat_)
                                                : encode_complete(af, sat_)),
      member_(af.size(), 0) {
    if (base == Base::Stable) {
        add_stable_clauses(af, vars_, sat_);
    }
    if (with_range) {
        add_range_clauses(af, vars_, sat_);
    }
}

std::vector<int> CompleteSearch::all_in_range() const {
    std::vector<int> lits;
    for (NodeId x = 0; x < af_.size(); ++x) {
        lits.push_back(vars_.range(x));
    }
    return lits;
}

std::optional<InSet> CompleteSearch::maximal(int target, Objective objective) {
    const int selector = sat_.new_var();
    std::vector<int> assumptions, clause;
    std::vector<char> in_objective(af_.size(), 0); // the candidate's objective set
    InSet candidate;
    auto record = [&] {
        candidate = model_in_set(af_, vars_, sat_);
        for (NodeId x = 0; x < af_.size(); ++x) {
            in_objective[x] = sat_.value(objective_var(x, objective)) ? 1 : 0;
        }
    };
    // The selector, the target if asked, and the candidate's objective set.
    auto assume_candidate = [&](bool with_target) {
        assumptions.assign(1, selector);
        if (with_target && target != 0) {
            assumptions.push_back(target);
        }
        for (NodeId x = 0; x < af_.size(); ++x) {
            if (in_objective[x]) {
                assumptions.push_back(objective_var(x, objective));
            }
        }
    };
    // "Some objective variable outside the candidate's set", under the selector. It rules out
    // the objective subsets of a set that is not maximal, which no later candidate needs.
    auto rule_out_candidate = [&] {
        clause.assign(1, -selector);
        for (NodeId x = 0; x < af_.size(); ++x) {
            if (!in_objective[x]) {
                clause.push_back(objective_var(x, objective));
            }
        }
        sat_.add_clause(clause);
    };
    std::optional<InSet> result;
    for (;;) {
        assumptions.assign(1, selector);
        if (target != 0) {
            assumptions.push_back(target);
        }
        if (!sat_.solve(assumptions)) {
            break; // every extension with the target lies under a larger one without it
        }
        record();
        // Grow while keeping the target.
        for (;;) {
            rule_out_candidate();
            assume_candidate(true);
            if (!sat_.solve(assumptions)) {
                break;
            }
            record();
        }
        // Maximal with the target; is any extension at all strictly larger?
        assume_candidate(false);
        if (!sat_.solve(assumptions)) {
            result = std::move(candidate);
            break;
        }
    }
    sat_.add_clause({-selector});
    return result;
}

std::optional<InSet> CompleteSearch::find(std::span<const int> assumptions) {
    if (!sat_.solve(assumptions)) {
        return std::nullopt;
    }
    return model_in_set(af_, vars_, sat_);
}

std::optional<InSet> CompleteSearch::strict_superset(const InSet& set,
                                                     std::span<const int> assumptions) {
    // "Some argument outside the set is in", switched on by a fresh selector so that the
    // clause can be retired after this call.
    const int selector = sat_.new_var();
    for (NodeId x : set) {
        member_[x] = 1;
    }
    scratch_.assign(1, -selector);
    for (NodeId x = 0; x < af_.size(); ++x) {
        if (!member_[x]) {
            scratch_.push_back(vars_.in(x));
        }
    }
    for (NodeId x : set) {
        member_[x] = 0;
    }
    sat_.add_clause(scratch_);
    scratch_.assign(assumptions.begin(), assumptions.end());
    scratch_.push_back(selector);
    for (NodeId x : set) {
        scratch_.push_back(vars_.in(x));
    }
    std::optional<InSet> found;
    if (sat_.solve(scratch_)) {
        found = model_in_set(af_, vars_, sat_);
    }
    sat_.add_clause({-selector});
    return found;
}

InSet CompleteSearch::grow(InSet start, std::span<const int> assumptions) {
    while (std::optional<InSet> bigger = strict_superset(start, assumptions)) {
        start = std::move(*bigger);
    }
    return start;
}

void CompleteSearch::forbid_subsets_of(const InSet& set, NodeId except) {
    for (NodeId x : set) {
        member_[x] = 1;
    }
    scratch_.clear();
    for (NodeId x = 0; x < af_.size(); ++x) {
        if (!member_[x] && x != except) {
            scratch_.push_back(vars_.in(x));
        }
    }
    for (NodeId x : set) {
        member_[x] = 0;
    }
    sat_.add_clause(scratch_);
}

std::optional<InSet> preferred_without(const Framework& af, NodeId query) {
    CompleteSearch search(af);
    const int not_query = -search.vars().in(query);
    // Most refutations are direct: an admissible set attacking the query, whose preferred
    // supersets all attack it too.
    const int query_out = search.vars().out(query);
    if (std::optional<InSet> attacking = search.find(std::span(&query_out, 1))) {
        return search.grow(std::move(*attacking));
    }
    // From now on the query is undecided in every candidate and every superset of one.
    search.sat().add_clause({-query_out});
    for (;;) {
        std::optional<InSet> current = search.find(std::span(&not_query, 1));
        if (!current) {
            return std::nullopt; // every complete extension without query lies under one with it
        }
        // Grow while staying without the query. Asking first for any strict superset settles
        // the common hard case (the set is already preferred) with one call instead of two.
        for (;;) {
            std::optional<InSet> bigger = search.strict_superset(*current, {});
            if (!bigger) {
                return current; // preferred, and without the query
            }
            if (!std::binary_search(bigger->begin(), bigger->end(), query)) {
                current = std::move(bigger);
                continue;
            }
            bigger = search.strict_superset(*current, std::span(&not_query, 1));
            if (!bigger) {
                break; // maximal without the query, and every way up takes the query
            }
            current = std::move(bigger);
        }
        search.forbid_subsets_of(*current, query);
    }
}

} // namespace culture::argu
