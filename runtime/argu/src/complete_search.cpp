#include "complete_search.h"

#include <algorithm>

namespace culture::argu {

CompleteSearch::CompleteSearch(const Framework& af, bool stable)
    : af_(af), vars_(encode_complete(af, sat_)), member_(af.size(), 0) {
    if (stable) {
        add_stable_clauses(af, vars_, sat_);
    }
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
