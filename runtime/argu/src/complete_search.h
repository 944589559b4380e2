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

// What a maximal search maximises: the in-set (preferred) or the range (semi-stable, stage).
enum class Objective : std::uint8_t { In, Range };

class CompleteSearch {
  public:
    // Searches the labellings of `base`; `with_range` adds the range variables (needed by
    // maximal(.., Objective::Range) and all_in_range()).
    explicit CompleteSearch(const Framework& af, Base base = Base::Complete,
                            bool with_range = false);

    const LabellingVars& vars() const { return vars_; }
    SatSolver& sat() { return sat_; }

    // An extension of the base satisfying the assumptions, or nullopt.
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

    // An extension satisfying `target` (a literal, 0 for none) whose objective set is maximal
    // among all extensions of the base, or nullopt when none satisfies it: µ-toksia's CEGAR.
    // Find a candidate with the target, grow its objective set while keeping the target, then
    // ask for any strictly larger one; the clauses that rule out what was seen are switched on
    // by a fresh selector and retired at the end, so the search can be reused.
    std::optional<InSet> maximal(int target, Objective objective);

    // The assumptions "every argument is in the range" (a stable labelling), for find().
    std::vector<int> all_in_range() const;

  private:
    int objective_var(NodeId x, Objective objective) const {
        return objective == Objective::In ? vars_.in(x) : vars_.range(x);
    }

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
