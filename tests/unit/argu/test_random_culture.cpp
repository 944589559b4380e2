// The random culture generator: structure as runtime/SEMANTICS.md (section 5) describes,
// deterministic per seed.

#include "culture/agents/population.h"
#include "culture/argu/acceptance.h"
#include "culture/base/rng.h"
#include "culture/model/opcodes.h"
#include "culture/random/random_culture.h"

#include <doctest/doctest.h>

using namespace culture;

TEST_CASE("the PRNG is pinned: same numbers everywhere") {
    base::Rng rng(1);
    // First outputs of xoshiro256** seeded by splitmix64(1); changing them changes every
    // experiment, so they are pinned.
    const std::uint64_t first = rng.next();
    base::Rng again(1);
    REQUIRE(again.next() == first);
    REQUIRE(first == 0xb3f2af6d0fc710c5ULL);
    for (int k = 0; k < 10000; ++k) {
        const auto v = rng.between(-3, 5);
        REQUIRE(v >= -3);
        REQUIRE(v <= 5);
        REQUIRE(rng.below(7) < 7);
    }
}

TEST_CASE("random cultures follow the authors' generator") {
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        const model::Culture c = random::random_culture(seed);
        INFO("seed " << seed);
        REQUIRE(c.arguments.size() >= 2);
        REQUIRE(c.arguments.size() <= 50);
        REQUIRE(c.arguments[0].motion);
        REQUIRE(c.arguments[0].name == "motion");
        REQUIRE(c.features.size() == c.arguments.size() - 1);
        REQUIRE(c.attacks.size() > 400);
        REQUIRE(c.attacks.size() < 1000);
        std::vector<bool> connected(c.arguments.size(), false);
        connected[0] = true;
        for (const model::Attack& a : c.attacks) {
            REQUIRE(a.attacker > a.target); // acyclic by index
            connected[a.attacker] = connected[a.target] = true;
        }
        for (bool k : connected) {
            REQUIRE(k);
        }
        for (std::size_t i = 1; i < c.arguments.size(); ++i) {
            const model::Argument& arg = c.arguments[i];
            REQUIRE(arg.hypothesis_cost == arg.fact_cost);
            REQUIRE(arg.hypothesis_cost >= 1);
            REQUIRE(arg.hypothesis_cost <= 20);
            REQUIRE(arg.fact_discloses == std::vector<model::FeatureId>{model::FeatureId(i - 1)});
            const model::Chunk& fact = c.chunks[arg.fact];
            REQUIRE(fact.size == 8);
            REQUIRE(c.code[fact.offset] == static_cast<std::uint8_t>(model::Opcode::LOAD_SELF));
            REQUIRE(c.code[fact.offset + 6] == static_cast<std::uint8_t>(model::Opcode::GT));
        }
        REQUIRE(c.nodes.size() == 4 * c.arguments.size() - 2);
        REQUIRE(c.find_node("motion.H.pro") == model::NodeId{0});
    }
}

TEST_CASE("random cultures and agents are deterministic for a seed") {
    const model::Culture a = random::random_culture(7), b = random::random_culture(7);
    REQUIRE(a.attacks == b.attacks);
    REQUIRE(a.node_attacks == b.node_attacks);
    REQUIRE(a.code == b.code);
    const auto x = std::get<std::vector<model::Agent>>(agents::draw_population(a, 5, 3, 0));
    const auto y = std::get<std::vector<model::Agent>>(agents::draw_population(a, 5, 3, 0));
    for (std::size_t k = 0; k < x.size(); ++k) {
        REQUIRE(x[k].values == y[k].values);
        REQUIRE(x[k].values.size() == a.features.size());
        for (auto v : x[k].values) {
            REQUIRE(v >= 0);
            REQUIRE(v <= 1000);
        }
    }
    REQUIRE(random::random_culture(8).attacks != a.attacks);
}

TEST_CASE("random cultures in the paper's reading") {
    random::RandomCultureOptions paper;
    paper.convention = random::Convention::Paper;
    bool costs_differ = false;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const model::Culture c = random::random_culture(seed, paper);
        INFO("seed " << seed);
        REQUIRE(c.arguments.size() == 50); // one component: nothing is dropped
        REQUIRE(c.attacks.size() == 400);  // distinct, no transitive step
        std::vector<bool> attacks_lower(c.arguments.size(), false);
        for (std::size_t k = 0; k < c.attacks.size(); ++k) {
            const model::Attack& a = c.attacks[k];
            REQUIRE(a.attacker > a.target);
            attacks_lower[a.attacker] = true;
            if (k > 0) {
                const model::Attack& p = c.attacks[k - 1];
                REQUIRE((p.attacker != a.attacker || p.target != a.target)); // distinct
            }
        }
        for (std::size_t i = 1; i < attacks_lower.size(); ++i) {
            REQUIRE(attacks_lower[i]); // the spanning tree: every argument reaches the motion
        }
        REQUIRE(c.arguments[0].hypothesis_cost == 0);
        for (std::size_t i = 1; i < c.arguments.size(); ++i) {
            const model::Argument& arg = c.arguments[i];
            for (std::int32_t cost : {arg.hypothesis_cost, arg.fact_cost}) {
                REQUIRE(cost >= 1);
                REQUIRE(cost <= 20);
            }
            costs_differ = costs_differ || arg.hypothesis_cost != arg.fact_cost;
        }
    }
    REQUIRE(costs_differ);
    paper.attack_samples = 48; // fewer than a spanning tree needs
    REQUIRE_THROWS_AS(random::random_culture(1, paper), std::invalid_argument);
    paper.attack_samples = 1226; // more than 50 * 49 / 2
    REQUIRE_THROWS_AS(random::random_culture(1, paper), std::invalid_argument);
    paper.attack_samples = 1225;
    REQUIRE(random::random_culture(1, paper).attacks.size() == 1225);
}
