#pragma once
// The reference the engine is tested against: every subset of a small framework (n <= 16),
// checked against Dung's definitions word for word. Exponential on purpose; shares no code with
// the engine.

#include "culture/argu/framework.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace culture::argu::testing {

using Set = std::uint32_t; // bit x = argument x

struct BruteForce {
    std::uint32_t n = 0;
    std::vector<Set> attackers; // attackers[x]: who attacks x
    std::vector<Set> targets;   // targets[x]: whom x attacks
    std::vector<Set> admissible, complete, preferred, stable, semi_stable, stage;
    Set grounded = 0, ideal = 0;

    explicit BruteForce(const Framework& af) : n(af.size()), attackers(n, 0), targets(n, 0) {
        for (NodeId x = 0; x < n; ++x) {
            for (NodeId t : af.targets(x)) {
                targets[x] |= Set{1} << t;
                attackers[t] |= Set{1} << x;
            }
        }
        std::vector<Set> conflict_free;
        for (Set s = 0; s < (Set{1} << n); ++s) {
            if (is_conflict_free(s)) {
                conflict_free.push_back(s);
            }
            if (!is_admissible(s)) {
                continue;
            }
            admissible.push_back(s);
            if (is_complete(s)) {
                complete.push_back(s);
            }
            if (attacked(s) == (full() & ~s)) {
                stable.push_back(s);
            }
        }
        for (Set s : admissible) {
            const bool maximal = std::none_of(admissible.begin(), admissible.end(),
                                              [&](Set t) { return t != s && (t & s) == s; });
            if (maximal) {
                preferred.push_back(s);
            }
        }
        // The least complete extension: contained in every complete one.
        grounded = full();
        for (Set s : complete) {
            grounded &= s;
        }
        semi_stable = range_maximal(complete);
        stage = range_maximal(conflict_free);
        // The largest admissible set inside every preferred extension (admissible sets are
        // closed under union within it, so the union of all such sets).
        Set in_all_preferred = full();
        for (Set s : preferred) {
            in_all_preferred &= s;
        }
        for (Set s : admissible) {
            if ((s & in_all_preferred) == s) {
                ideal |= s;
            }
        }
    }

    Set range(Set s) const { return s | attacked(s); }
    // The members of `sets` whose range no other member's range strictly contains.
    std::vector<Set> range_maximal(const std::vector<Set>& sets) const {
        std::vector<Set> out;
        for (Set s : sets) {
            const Set r = range(s);
            const bool maximal = std::none_of(sets.begin(), sets.end(), [&](Set t) {
                const Set rt = range(t);
                return rt != r && (rt & r) == r;
            });
            if (maximal) {
                out.push_back(s);
            }
        }
        return out;
    }

    Set full() const { return n == 32 ? ~Set{0} : (Set{1} << n) - 1; }

    Set attacked(Set s) const {
        Set out = 0;
        for (NodeId x = 0; x < n; ++x) {
            if (s >> x & 1U) {
                out |= targets[x];
            }
        }
        return out;
    }
    bool defends(Set s, NodeId x) const { return (attackers[x] & ~attacked(s)) == 0; }
    bool is_conflict_free(Set s) const { return (attacked(s) & s) == 0; }
    bool is_admissible(Set s) const {
        if (!is_conflict_free(s)) {
            return false;
        }
        for (NodeId x = 0; x < n; ++x) {
            if ((s >> x & 1U) && !defends(s, x)) {
                return false;
            }
        }
        return true;
    }
    bool is_complete(Set s) const {
        for (NodeId x = 0; x < n; ++x) {
            if (!(s >> x & 1U) && defends(s, x)) {
                return false;
            }
        }
        return true;
    }

    static bool in_all(const std::vector<Set>& sets, NodeId x) {
        return std::all_of(sets.begin(), sets.end(), [&](Set s) { return (s >> x & 1U) != 0; });
    }
    static bool in_some(const std::vector<Set>& sets, NodeId x) {
        return std::any_of(sets.begin(), sets.end(), [&](Set s) { return (s >> x & 1U) != 0; });
    }
};

inline Set to_set(const std::vector<NodeId>& members) {
    Set s = 0;
    for (NodeId x : members) {
        s |= Set{1} << x;
    }
    return s;
}

} // namespace culture::argu::testing
