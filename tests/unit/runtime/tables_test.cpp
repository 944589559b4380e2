// DialogueTables: the dense and the sparse layout give identical dialogues, sweeps and
// strategies' choices; Auto keeps dense rows for small cultures only; and the tables of a large
// sparse culture hold bytes in proportion to its attacks, not to the square of its nodes.

#include "culture/agents/population.h"
#include "culture/base/rng.h"
#include "culture/dialogue/dialogue.h"
#include "culture/dialogue/fast.h"
#include "culture/random/random_culture.h"
#include "culture/vm/verdicts.h"
#include "test_cultures.h"

#include <doctest/doctest.h>
#include <memory>

using namespace culture;
using namespace culture::dialogue;
using model::Role;

namespace {

constexpr const char* kStrategies[] = {"random",    "min_cost", "offensive", "defensive",
                                       "cornering", "prudent",  "assured"};

// One culture under one layout, with every built-in strategy built on it.
struct Laid {
    Laid(const model::Culture& c, Layout layout) : tables(c, layout), fast(tables) {
        for (const char* name : kStrategies) {
            strategies.push_back(make_strategy(name, tables));
        }
    }
    DialogueTables tables;
    FastDialogue fast;
    std::vector<std::unique_ptr<Strategy>> strategies;
};

// Random cultures of both conventions and sizes from ~200 to ~2,400 nodes, some per feature.
model::Culture culture_for(std::uint64_t seed) {
    random::RandomCultureOptions o;
    if (seed % 2 == 0) {
        o.convention = random::Convention::Paper;
        o.arguments = 150 + static_cast<std::uint32_t>(seed) * 20;
        o.attack_samples = o.arguments * 3;
    }
    model::Culture c = random::random_culture(seed, o);
    if (seed % 3 == 0) {
        c.accounting = model::Accounting::PerFeature;
        base::Rng rng(seed ^ 0xfeed);
        for (auto& f : c.features) {
            f.cost = static_cast<std::int32_t>(rng.between(0, 12));
        }
    }
    return c;
}

} // namespace

TEST_CASE("dense and sparse tables play the same dialogues, sweeps and knowledge-based games") {
    int dialogues = 0;
    int sparse_by_default = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        const model::Culture c = culture_for(seed);
        Laid dense(c, Layout::Dense), sparse(c, Layout::Sparse);
        REQUIRE(dense.tables.dense());
        REQUIRE_FALSE(sparse.tables.dense());
        sparse_by_default += DialogueTables(c).dense() ? 0 : 1;
        for (NodeId n = 0; n < dense.tables.nodes(); n += 7) {
            for (NodeId m = 0; m < dense.tables.nodes(); m += 5) {
                REQUIRE(dense.tables.attacks(n, m) == sparse.tables.attacks(n, m));
            }
        }
        auto agents = std::get<std::vector<model::Agent>>(agents::draw_population(c, 6, seed, 1));
        vm::VerdictEvaluator verdicts(c);
        base::Rng rng(seed);
        for (std::size_t i = 0; i < agents.size(); ++i) {
            for (std::size_t j = 0; j < agents.size(); ++j) {
                if (i == j) {
                    continue;
                }
                const auto bits = verdicts.evaluate(agents[i].values, agents[j].values);
                const Descriptions who{agents[i].values, agents[j].values};
                for (std::size_t s = 0; s < std::size(kStrategies); ++s) {
                    CAPTURE(seed);
                    CAPTURE(kStrategies[s]);
                    const std::uint64_t dialogue_seed = rng.next();
                    const auto g = static_cast<std::int32_t>(rng.below(61));
                    const std::array<std::int32_t, 2> budgets =
                        s % 2 == 0 ? std::array{g, g}
                                   : std::array{kUnlimitedBudget, kUnlimitedBudget};
                    const Strategy& sd = *dense.strategies[s];
                    const Strategy& ss = *sparse.strategies[s];
                    REQUIRE(dense.fast.play(bits, budgets, sd, sd, dialogue_seed, who) ==
                            sparse.fast.play(bits, budgets, ss, ss, dialogue_seed, who));
                    const auto dense_moves = dense.fast.last_moves();
                    const auto sparse_moves = sparse.fast.last_moves();
                    REQUIRE(std::vector(dense_moves.begin(), dense_moves.end()) ==
                            std::vector(sparse_moves.begin(), sparse_moves.end()));

                    std::vector<FastResult> swept_dense(61), swept_sparse(61);
                    dense.fast.sweep(bits, sd, sd, dialogue_seed, swept_dense, who);
                    sparse.fast.sweep(bits, ss, ss, dialogue_seed, swept_sparse, who);
                    REQUIRE(swept_dense == swept_sparse);

                    DialogueConfig config;
                    config.seed = dialogue_seed;
                    Dialogue kd(dense.tables, make_player(agents[i], budgets[0], &sd),
                                make_player(agents[j], budgets[1], &sd), config);
                    Dialogue ks(sparse.tables, make_player(agents[i], budgets[0], &ss),
                                make_player(agents[j], budgets[1], &ss), config);
                    kd.run();
                    ks.run();
                    const Outcome od = kd.outcome(), os = ks.outcome();
                    REQUIRE(od.winner == os.winner);
                    REQUIRE(od.end == os.end);
                    REQUIRE(od.objective == os.objective);
                    REQUIRE(od.moves.size() == os.moves.size());
                    for (std::size_t k = 0; k < od.moves.size(); ++k) {
                        REQUIRE(od.moves[k].node == os.moves[k].node);
                    }
                    ++dialogues;
                }
            }
        }
    }
    CHECK(dialogues == 8 * 30 * 7);
    // The larger paper-convention cultures are sparse enough for Auto to choose the lists.
    CHECK(sparse_by_default > 0);
}

TEST_CASE("Auto keeps dense rows for small or dense frameworks only") {
    CHECK(choose_dense(190, 3'420));            // a random culture of the study
    CHECK(choose_dense(kAlwaysDenseNodes, 0));  // small: always
    CHECK_FALSE(choose_dense(80'000, 280'000)); // a 20,000-argument chain
    CHECK(choose_dense(4'000, 4'000 * 1'000));  // a thousand attackers per node
    CHECK(DialogueTables(test::seat_culture()).dense());
}

TEST_CASE("a 50,000-argument chain's tables hold bytes in proportion to its attacks") {
    const model::Culture c = test::chain_culture(50'000);
    const DialogueTables tables(c);
    REQUIRE(tables.nodes() == 199'998);
    CHECK_FALSE(tables.dense());
    // Dense rows would be 2 * nodes^2 / 8 bytes = 10 GB; the lists are a few MB. The bound is
    // per node and per attack, so it fails for anything that grows with nodes squared.
    const std::size_t per_item = 40;
    CHECK(tables.bytes() <= per_item * (c.nodes.size() + c.node_attacks.size()));
    MESSAGE("tables of " << c.nodes.size() << " nodes, " << c.node_attacks.size()
                         << " attacks: " << tables.bytes() << " bytes");

    // And they play: the older agent's hypotheses and facts carry it down the whole chain.
    auto defensive = make_strategy("defensive", tables);
    FastDialogue fast(tables);
    vm::VerdictEvaluator verdicts(c);
    const auto bits = verdicts.evaluate(c.agents[0].values, c.agents[1].values);
    const FastResult r =
        fast.play(bits, {kUnlimitedBudget, kUnlimitedBudget}, *defensive, *defensive);
    CHECK(r.end == EndKind::Convinced);
    CHECK(r.moves > 1);
    Dialogue d(tables, make_player(c.agents[0], kUnlimitedBudget, defensive.get()),
               make_player(c.agents[1], kUnlimitedBudget, defensive.get()), {});
    d.run();
    const Outcome o = d.outcome();
    CHECK(o.winner == r.winner);
    CHECK(o.moves.size() == r.moves);
}
