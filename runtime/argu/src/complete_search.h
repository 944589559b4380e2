#pragma once
// SAT search over the complete labellings of one framework, the building block of the exact
// procedures: find a complete extension under assumptions, grow one to a maximal (preferred)
// superset, and forbid the subsets of a set found before (the CEGAR loop of µ-toksia).

#include "culture/argu/framework.h"
#include "encoding.h"
#include "sat_solver.h"

#include <optional>
#include <span>
#include <vector>

namespace culture::argu {

using InSet = std::vector<NodeId>; // ascending

class CompleteSearch {
  public:
    explicit CompleteSearch(const Framework& af, bool stable = false);

    const LabellingVars& vars() const { return vars_; }
    SatSolver& sat() { return sat_; }

    // A complete (stable, if so built) extension satisfying the assumptions, or nullopt.
    std::optional<InSet> find(std::span<const int> assumptions = {});

    // A complete extension strictly containing `set` and satisfying the assumptions.
    std::optional<InSet> strict_superset(const InSet& set, std::span<const int> assumptions);

    // A maximal complete extension containing `start` (itself complete) and satisfying the
    // assumptions, reached by asking repeatedly for a strict superset.
    InSet grow(InSet start, std::span<const int> assumptions = {});

    // Adds a permanent clause: every later extension has an argument outside `set` other
    // than `except` (pass kNone to leave none out).
    static constexpr NodeId kNone = ~NodeId{0};
    void forbid_subsets_of(const InSet& set, NodeId except = kNone);

  private:
    const Framework& af_;
    SatSolver sat_;
    LabellingVars vars_;
    std::vector<int> scratch_;
    std::vector<char> member_;
};

// DS-PR core: a preferred extension of `af` that does not contain `query`, or nullopt when
// `query` is in every preferred extension.
std::optional<InSet> preferred_without(const Framework& af, NodeId query);

} // namespace culture::argu
