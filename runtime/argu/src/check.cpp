#include "culture/argu/check.h"

#include "complete_search.h"

namespace culture::argu {

namespace {

// The arguments attacked by `set`.
Bitset attacked_by(const Framework& af, const Bitset& set) {
    Bitset out(af.size());
    set.for_each([&](std::size_t x) {
        for (NodeId t : af.targets(static_cast<NodeId>(x))) {
            out.set(t);
        }
    });
    return out;
}

// x is defended by `set`: each attacker of x is attacked by `set`.
bool defended(const Framework& af, const Bitset& attacked, NodeId x) {
    for (NodeId a : af.attackers(x)) {
        if (!attacked.test(a)) {
            return false;
        }
    }
    return true;
}

} // namespace

Bitset to_bitset(const Framework& af, std::span<const NodeId> members) {
    Bitset set(af.size());
    for (NodeId x : members) {
        set.set(x);
    }
    return set;
}

bool is_conflict_free(const Framework& af, const Bitset& set) {
    const Bitset attacked = attacked_by(af, set);
    bool free = true;
    set.for_each([&](std::size_t x) { free = free && !attacked.test(x); });
    return free;
}

bool is_admissible(const Framework& af, const Bitset& set) {
    if (set.size() != af.size() || !is_conflict_free(af, set)) {
        return false;
    }
    const Bitset attacked = attacked_by(af, set);
    bool ok = true;
    set.for_each([&](std::size_t x) { ok = ok && defended(af, attacked, static_cast<NodeId>(x)); });
    return ok;
}

bool is_complete(const Framework& af, const Bitset& set) {
    if (!is_admissible(af, set)) {
        return false;
    }
    const Bitset attacked = attacked_by(af, set);
    for (NodeId x = 0; x < af.size(); ++x) {
        if (!set.test(x) && defended(af, attacked, x)) {
            return false;
        }
    }
    return true;
}

bool is_stable(const Framework& af, const Bitset& set) {
    if (set.size() != af.size() || !is_conflict_free(af, set)) {
        return false;
    }
    const Bitset attacked = attacked_by(af, set);
    for (NodeId x = 0; x < af.size(); ++x) {
        if (!set.test(x) && !attacked.test(x)) {
            return false;
        }
    }
    return true;
}

bool is_grounded(const Framework& af, const Bitset& set) {
    // Iterate the characteristic function from the empty set, the definition itself.
    Bitset current(af.size());
    for (;;) {
        const Bitset attacked = attacked_by(af, current);
        Bitset next(af.size());
        for (NodeId x = 0; x < af.size(); ++x) {
            if (defended(af, attacked, x)) {
                next.set(x);
            }
        }
        if (next == current) {
            return set == current;
        }
        current = next;
    }
}

bool is_preferred(const Framework& af, const Bitset& set) {
    if (!is_admissible(af, set)) {
        return false;
    }
    // Maximal iff no complete extension strictly contains it: one SAT call.
    CompleteSearch search(af);
    std::vector<int> assumptions;
    for (NodeId x = 0; x < af.size(); ++x) {
        if (set.test(x)) {
            assumptions.push_back(search.vars().in(x));
        }
    }
    InSet members = set.to_vector();
    search.forbid_subsets_of(members);
    return !search.find(assumptions).has_value();
}

namespace {

// No extension of `base` has a range strictly larger than the range of `set`.
bool range_is_maximal(const Framework& af, Base base, const Bitset& set) {
    const Bitset attacked = attacked_by(af, set);
    CompleteSearch search(af, base, true);
    std::vector<int> assumptions, outside;
    for (NodeId x = 0; x < af.size(); ++x) {
        if (set.test(x) || attacked.test(x)) {
            assumptions.push_back(search.vars().range(x));
        } else {
            outside.push_back(search.vars().range(x));
        }
    }
    if (outside.empty()) {
        return true; // the range is everything
    }
    search.sat().add_clause(outside);
    return !search.find(assumptions).has_value();
}

} // namespace

bool is_semi_stable(const Framework& af, const Bitset& set) {
    return is_complete(af, set) && range_is_maximal(af, Base::Complete, set);
}

bool is_stage(const Framework& af, const Bitset& set) {
    return set.size() == af.size() && is_conflict_free(af, set) &&
           range_is_maximal(af, Base::ConflictFree, set);
}

bool is_ideal(const Framework& af, const Bitset& set) {
    if (!is_admissible(af, set)) {
        return false;
    }
    // Arguments out in some complete labelling, one question each.
    Bitset safe(af.size(), true);
    for (NodeId x = 0; x < af.size(); ++x) {
        CompleteSearch search(af);
        const int out = search.vars().out(x);
        if (search.find(std::span(&out, 1))) {
            safe.reset(x);
        }
    }
    // The largest admissible subset of the safe arguments, by dropping until nothing changes.
    Bitset largest = safe;
    for (bool changed = true; changed;) {
        changed = false;
        const Bitset attacked = attacked_by(af, largest);
        for (NodeId x = 0; x < af.size(); ++x) {
            if (largest.test(x) && (attacked.test(x) || !defended(af, attacked, x))) {
                largest.reset(x);
                changed = true;
            }
        }
    }
    return set == largest;
}

bool is_extension(const Framework& af, Semantics semantics, const Bitset& set) {
    switch (semantics) {
    case Semantics::Admissible:
        return is_admissible(af, set);
    case Semantics::SemiStable:
        return is_semi_stable(af, set);
    case Semantics::Stage:
        return is_stage(af, set);
    case Semantics::Ideal:
        return is_ideal(af, set);
    case Semantics::Complete:
        return is_complete(af, set);
    case Semantics::Preferred:
        return is_preferred(af, set);
    case Semantics::Stable:
        return is_stable(af, set);
    case Semantics::Grounded:
        return is_grounded(af, set);
    }
    return false;
}

} // namespace culture::argu
