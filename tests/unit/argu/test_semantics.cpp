// Property tests: every task on thousands of random small frameworks, against brute force.

#include "brute_force.h"
#include "culture/argu/acceptance.h"
#include "culture/argu/check.h"
#include "culture/argu/grounded.h"
#include "culture/argu/solve.h"
#include "random_framework.h"

#include <doctest/doctest.h>
#include <set>
#include <stdexcept>

using namespace culture::argu;
using namespace culture::argu::testing;

namespace {

std::vector<Set> extensions_of(const BruteForce& bf, Semantics s) {
    switch (s) {
    case Semantics::Admissible:
        return bf.admissible;
    case Semantics::SemiStable:
        return bf.semi_stable;
    case Semantics::Stage:
        return bf.stage;
    case Semantics::Ideal:
        return {bf.ideal};
    case Semantics::Complete:
        return bf.complete;
    case Semantics::Preferred:
        return bf.preferred;
    case Semantics::Stable:
        return bf.stable;
    case Semantics::Grounded:
        return {bf.grounded};
    }
    return {};
}

constexpr Semantics kAll[] = {Semantics::Admissible, Semantics::Complete,   Semantics::Preferred,
                              Semantics::Stable,     Semantics::SemiStable, Semantics::Stage,
                              Semantics::Ideal,      Semantics::Grounded};
constexpr Semantics kEnumerable[] = {Semantics::Complete, Semantics::Preferred, Semantics::Stable,
                                     Semantics::Grounded};

} // namespace

TEST_CASE("decide, witnesses and the hot path agree with brute force") {
    culture::base::Rng rng(20240611);
    Workspace ws;
    for (int round = 0; round < 1500; ++round) {
        const Framework af = random_framework(rng, 9);
        const BruteForce bf(af);
        FrameworkQueries many(af);
        for (NodeId q = 0; q < af.size(); ++q) {
            REQUIRE(many.sceptically_preferred(q) == BruteForce::in_all(bf.preferred, q));
            for (Semantics s : kAll) {
                const auto exts = extensions_of(bf, s);
                for (Mode mode : {Mode::Credulous, Mode::Sceptical}) {
                    const bool expected = mode == Mode::Credulous ? BruteForce::in_some(exts, q)
                                                                  : BruteForce::in_all(exts, q);
                    const Decision d = decide(af, Task{mode, s}, q);
                    INFO("round " << round << " n " << af.size() << " query " << q << " task "
                                  << task_name(Task{mode, s}));
                    REQUIRE(d.accepted == expected);
                    const bool wants_witness = (mode == Mode::Credulous) == expected;
                    if (wants_witness && !(s == Semantics::Stable && exts.empty())) {
                        REQUIRE(d.witness.has_value());
                    }
                    if (d.witness) {
                        const Set w = to_set(*d.witness);
                        REQUIRE(std::find(exts.begin(), exts.end(), w) != exts.end());
                        REQUIRE(((w >> q) & 1U) == (mode == Mode::Credulous ? 1U : 0U));
                    }
                }
            }
            REQUIRE(sceptically_preferred(af, q, ws) == BruteForce::in_all(bf.preferred, q));
            REQUIRE(credulously_preferred(af, q, ws) == BruteForce::in_some(bf.preferred, q));
            REQUIRE(grounded_accepted(af, q, ws) == (((bf.grounded >> q) & 1U) != 0));
        }
        // Again, in the other order, now mostly answered by the kept extensions.
        for (NodeId q = af.size(); q-- > 0;) {
            REQUIRE(many.sceptically_preferred(q) == BruteForce::in_all(bf.preferred, q));
        }
    }
}

TEST_CASE("queries on an active-node mask equal queries on the induced framework") {
    culture::base::Rng rng(77);
    Workspace ws;
    for (int round = 0; round < 2000; ++round) {
        const Framework af = random_framework(rng, 10);
        Bitset active(af.size());
        std::vector<NodeId> keep;
        for (NodeId x = 0; x < af.size(); ++x) {
            if (rng.below(4) != 0) {
                active.set(x);
                keep.push_back(x);
            }
        }
        std::vector<NodeId> local(af.size(), ~NodeId{0});
        for (NodeId k = 0; k < keep.size(); ++k) {
            local[keep[k]] = k;
        }
        std::vector<Attack> attacks;
        for (const Attack& a : af.attack_list()) {
            if (active.test(a.attacker) && active.test(a.target)) {
                attacks.push_back({local[a.attacker], local[a.target]});
            }
        }
        const Framework induced(static_cast<std::uint32_t>(keep.size()), attacks);
        const BruteForce bf(induced);
        for (NodeId k = 0; k < keep.size(); ++k) {
            INFO("round " << round);
            REQUIRE(sceptically_preferred(af, active, keep[k], ws) ==
                    BruteForce::in_all(bf.preferred, k));
            REQUIRE(credulously_preferred(af, active, keep[k], ws) ==
                    BruteForce::in_some(bf.preferred, k));
            REQUIRE(grounded_accepted(af, active, keep[k], ws) == (((bf.grounded >> k) & 1U) != 0));
        }
    }
}

TEST_CASE("enumeration and single extensions agree with brute force") {
    REQUIRE_THROWS_AS(
        each_extension(Framework(0, {}), Semantics::Stage, [](const Extension&) { return true; }),
        std::invalid_argument);
    culture::base::Rng rng(4242);
    for (int round = 0; round < 1500; ++round) {
        const Framework af = random_framework(rng, 9);
        const BruteForce bf(af);
        for (Semantics s : kAll) {
            const auto expected_list = extensions_of(bf, s);
            const std::set<Set> expected(expected_list.begin(), expected_list.end());
            const auto one = some_extension(af, s);
            INFO("round " << round << " SE-" << semantics_name(s));
            REQUIRE(one.has_value() == !expected.empty());
            if (one) {
                REQUIRE(expected.count(to_set(*one)) == 1);
            }
        }
        for (Semantics s : kEnumerable) {
            const auto expected_list = extensions_of(bf, s);
            const std::set<Set> expected(expected_list.begin(), expected_list.end());
            std::multiset<Set> found;
            each_extension(af, s, [&](const Extension& e) {
                found.insert(to_set(e));
                return true;
            });
            INFO("round " << round << " semantics " << static_cast<int>(s));
            REQUIRE(found.size() == expected.size()); // each extension once
            REQUIRE(std::set<Set>(found.begin(), found.end()) == expected);
        }
    }
}

TEST_CASE("the witness checks agree with brute force on every subset") {
    culture::base::Rng rng(99);
    for (int round = 0; round < 300; ++round) {
        const Framework af = random_framework(rng, 7);
        const BruteForce bf(af);
        for (Set s = 0; s < (Set{1} << af.size()); ++s) {
            Bitset b(af.size());
            for (NodeId x = 0; x < af.size(); ++x) {
                b.assign(x, (s >> x) & 1U);
            }
            auto contains = [&](const std::vector<Set>& v) {
                return std::find(v.begin(), v.end(), s) != v.end();
            };
            REQUIRE(is_conflict_free(af, b) == bf.is_conflict_free(s));
            REQUIRE(is_admissible(af, b) == bf.is_admissible(s));
            REQUIRE(is_complete(af, b) == contains(bf.complete));
            REQUIRE(is_preferred(af, b) == contains(bf.preferred));
            REQUIRE(is_stable(af, b) == contains(bf.stable));
            REQUIRE(is_grounded(af, b) == (s == bf.grounded));
            REQUIRE(is_semi_stable(af, b) == contains(bf.semi_stable));
            REQUIRE(is_stage(af, b) == contains(bf.stage));
            REQUIRE(is_ideal(af, b) == (s == bf.ideal));
        }
    }
}

TEST_CASE("edge cases: empty framework, self-attack, odd and even cycles") {
    SUBCASE("empty framework") {
        const Framework af(0, {});
        REQUIRE(some_extension(af, Semantics::Preferred) == Extension{});
        REQUIRE(some_extension(af, Semantics::Stable) == Extension{});
        REQUIRE(each_extension(af, Semantics::Complete, [](const Extension&) { return true; }) ==
                1);
    }
    SUBCASE("a self-attacking argument is never accepted") {
        const Attack attacks[] = {{0, 0}};
        const Framework af(1, attacks);
        Workspace ws;
        REQUIRE_FALSE(credulously_preferred(af, 0, ws));
        REQUIRE_FALSE(sceptically_preferred(af, 0, ws));
        REQUIRE_FALSE(some_extension(af, Semantics::Stable).has_value());
        REQUIRE(decide(af, Task{Mode::Sceptical, Semantics::Stable}, 0).accepted); // vacuous
    }
    SUBCASE("odd cycle: only the empty preferred extension") {
        const Attack attacks[] = {{0, 1}, {1, 2}, {2, 0}};
        const Framework af(3, attacks);
        Workspace ws;
        REQUIRE_FALSE(sceptically_preferred(af, 0, ws));
        REQUIRE(some_extension(af, Semantics::Preferred) == Extension{});
    }
    SUBCASE("even cycle under an attacker: sceptical through both branches") {
        // 0 <-> 1, both attack 2, 2 attacks 3: 3 is in every preferred extension.
        const Attack attacks[] = {{0, 1}, {1, 0}, {0, 2}, {1, 2}, {2, 3}};
        const Framework af(4, attacks);
        Workspace ws;
        REQUIRE(sceptically_preferred(af, 3, ws));
        REQUIRE_FALSE(grounded_accepted(af, 3, ws));
        REQUIRE_FALSE(sceptically_preferred(af, 0, ws));
        REQUIRE(credulously_preferred(af, 0, ws));
    }
}
