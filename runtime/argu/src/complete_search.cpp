#include "complete_search.h"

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

InSet CompleteSearch::grow(InSet start, std::span<const int> assumptions) {
    for (;;) {
        // "Some argument outside the current set is in", switched on by a fresh selector so
        // the clause can be retired after this step.
        const int selector = sat_.new_var();
        for (NodeId x : start) {
            member_[x] = 1;
        }
        scratch_.assign(1, -selector);
        for (NodeId x = 0; x < af_.size(); ++x) {
            if (!member_[x]) {
                scratch_.push_back(vars_.in(x));
            }
        }
        for (NodeId x : start) {
            member_[x] = 0;
        }
        sat_.add_clause(scratch_);
        scratch_.assign(assumptions.begin(), assumptions.end());
        scratch_.push_back(selector);
        for (NodeId x : start) {
            scratch_.push_back(vars_.in(x));
        }
        const bool bigger = sat_.solve(scratch_);
        if (bigger) {
            start = model_in_set(af_, vars_, sat_);
        }
        sat_.add_clause({-selector});
        if (!bigger) {
            return start;
        }
    }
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
    const int with_query = search.vars().in(query);
    for (;;) {
        std::optional<InSet> candidate = search.find(std::span(&not_query, 1));
        if (!candidate) {
            return std::nullopt; // every complete extension without query lies under one with it
        }
        // Maximal among the complete extensions without the query ...
        InSet widest = search.grow(std::move(*candidate), std::span(&not_query, 1));
        // ... and preferred unless it grows further, which then needs the query.
        std::vector<int> assumptions{with_query};
        for (NodeId x : widest) {
            assumptions.push_back(search.vars().in(x));
        }
        if (!search.find(assumptions)) {
            return widest;
        }
        search.forbid_subsets_of(widest, query);
    }
}

} // namespace culture::argu
