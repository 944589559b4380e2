// The knowledge-based dialogue (VM against knowledge) and the fast path (verifier bits) must
// play identical dialogues; the budget sweep must equal playing every budget.

#include "culture/agents/population.h"
#include "culture/base/rng.h"
#include "culture/dialogue/dialogue.h"
#include "culture/dialogue/fast.h"
#include "culture/random/random_culture.h"
#include "culture/vm/verdicts.h"
#include "test_cultures.h"

#include <doctest/doctest.h>

using namespace culture;
using namespace culture::dialogue;
using model::Role;

namespace {

struct Setup {
    model::Culture culture;
    std::vector<model::Agent> agents;
};

Setup random_setup(std::uint64_t seed, bool per_feature) {
    Setup s{random::random_culture(seed), {}};
    if (per_feature) {
        s.culture.accounting = model::Accounting::PerFeature;
        base::Rng rng(seed ^ 0xfeed);
        for (auto& f : s.culture.features) {
            f.cost = static_cast<std::int32_t>(rng.between(0, 12));
        }
    }
    s.agents = std::get<std::vector<model::Agent>>(agents::draw_population(s.culture, 8, seed, 1));
    return s;
}

} // namespace

TEST_CASE("knowledge-based and fast dialogues agree on thousands of random dialogues") {
    int dialogues = 0;
    int conceded = 0;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        Setup s = random_setup(seed, seed % 3 == 0);
        DialogueTables tables(s.culture);
        FastDialogue fast(tables);
        vm::VerdictEvaluator verdicts(s.culture);
        std::vector<std::unique_ptr<Strategy>> strategies;
        for (const char* name :
             {"random", "min_cost", "offensive", "defensive", "cornering", "prudent", "assured"}) {
            strategies.push_back(make_strategy(name, tables));
        }
        base::Rng rng(seed);
        for (std::size_t i = 0; i < s.agents.size(); ++i) {
            for (std::size_t j = 0; j < s.agents.size(); ++j) {
                if (i == j) {
                    continue;
                }
                auto bits = verdicts.evaluate(s.agents[i].values, s.agents[j].values);
                for (int k = 0; k < 6; ++k) {
                    const Strategy& sp = *strategies[rng.below(strategies.size())];
                    const Strategy& so = *strategies[rng.below(strategies.size())];
                    std::array<std::int32_t, 2> budgets{static_cast<std::int32_t>(rng.below(61)),
                                                        static_cast<std::int32_t>(rng.below(61))};
                    if (k == 0) {
                        budgets = {kUnlimitedBudget, kUnlimitedBudget};
                    }
                    std::uint64_t dialogue_seed = rng.next();
                    FastResult r = fast.play(bits, budgets, sp, so, dialogue_seed,
                                             {s.agents[i].values, s.agents[j].values});
                    DialogueConfig config;
                    config.seed = dialogue_seed;
                    config.objective = false;
                    Dialogue d(tables, make_player(s.agents[i], budgets[0], &sp),
                               make_player(s.agents[j], budgets[1], &so), config);
                    d.run();
                    Outcome o = d.outcome();
                    CAPTURE(seed);
                    CAPTURE(sp.name());
                    CAPTURE(so.name());
                    REQUIRE(o.winner == r.winner);
                    REQUIRE(o.end == r.end);
                    REQUIRE(o.spent == r.spent);
                    REQUIRE(o.moves.size() == r.moves);
                    auto moves = fast.last_moves();
                    for (std::size_t m = 0; m < o.moves.size(); ++m) {
                        REQUIRE(o.moves[m].node == moves[m]);
                    }
                    ++dialogues;
                    conceded += r.end == EndKind::Conceded ? 1 : 0;
                }
            }
        }
    }
    CHECK(dialogues >= 4000);
    CHECK(conceded > 0);
    CHECK(conceded < dialogues);
}

TEST_CASE("the budget sweep gives exactly the per-budget results") {
    std::uint64_t played = 0;
    std::uint64_t budgets = 0;
    for (std::uint64_t seed = 20; seed < 26; ++seed) {
        Setup s = random_setup(seed, seed % 2 == 0);
        DialogueTables tables(s.culture);
        FastDialogue fast(tables);
        vm::VerdictEvaluator verdicts(s.culture);
        for (const char* name :
             {"random", "min_cost", "offensive", "defensive", "cornering", "prudent", "assured"}) {
            auto strategy = make_strategy(name, tables);
            for (std::size_t i = 0; i < s.agents.size(); ++i) {
                for (std::size_t j = 0; j < s.agents.size(); ++j) {
                    if (i == j) {
                        continue;
                    }
                    auto bits = verdicts.evaluate(s.agents[i].values, s.agents[j].values);
                    std::vector<FastResult> swept(61);
                    played += fast.sweep(bits, *strategy, *strategy, i * 31 + j, swept,
                                         {s.agents[i].values, s.agents[j].values});
                    budgets += swept.size();
                    for (std::int32_t g = 0; g < 61; ++g) {
                        CAPTURE(name);
                        CAPTURE(g);
                        REQUIRE(swept[static_cast<std::size_t>(g)] ==
                                fast.play(bits, {g, g}, *strategy, *strategy, i * 31 + j,
                                          {s.agents[i].values, s.agents[j].values}));
                    }
                }
            }
        }
    }
    MESSAGE("sweep played " << played << " dialogues for " << budgets << " budgets");
    CHECK(played < budgets);
}

namespace {

// A user strategy that reads budgets (the cheapest move when short of budget, the dearest
// otherwise) and does not override budget_blind(): the sweep must not share its prefixes.
class BudgetReader final : public Strategy {
  public:
    std::string_view name() const override { return "budget_reader"; }
    NodeId choose(const MoveContext& context, std::span<const NodeId> affordable,
                  base::Rng&) const override {
        const bool short_of_budget = context.remaining(context.mover) < 15;
        NodeId best = affordable.front();
        for (NodeId n : affordable) {
            const std::int32_t c = context.cost(context.mover, n),
                               b = context.cost(context.mover, best);
            if (short_of_budget ? c < b : c > b) {
                best = n;
            }
        }
        return best;
    }
};

} // namespace

TEST_CASE("a strategy is not budget-blind unless it says so; built-ins say what they are") {
    const BudgetReader reader;
    CHECK_FALSE(reader.budget_blind());
    Setup s = random_setup(31, false);
    DialogueTables tables(s.culture);
    for (const char* name : {"random", "min_cost", "offensive", "defensive", "assured"}) {
        CHECK(make_strategy(name, tables)->budget_blind());
    }
    for (const char* name : {"cornering", "prudent"}) {
        CHECK_FALSE(make_strategy(name, tables)->budget_blind());
    }
    FastDialogue fast(tables);
    vm::VerdictEvaluator verdicts(s.culture);
    std::uint64_t played = 0;
    for (std::size_t i = 0; i < s.agents.size(); ++i) {
        for (std::size_t j = 0; j < s.agents.size(); ++j) {
            if (i == j) {
                continue;
            }
            auto bits = verdicts.evaluate(s.agents[i].values, s.agents[j].values);
            std::vector<FastResult> swept(41);
            played += fast.sweep(bits, reader, reader, 0, swept);
            for (std::int32_t g = 0; g < 41; ++g) {
                CAPTURE(g);
                REQUIRE(swept[static_cast<std::size_t>(g)] ==
                        fast.play(bits, {g, g}, reader, reader, 0));
            }
        }
    }
    CHECK(played == s.agents.size() * (s.agents.size() - 1) * 41);
}

TEST_CASE("the fast path reproduces the seat culture's hand-checked ends") {
    model::Culture c = test::seat_culture();
    DialogueTables tables(c);
    FastDialogue fast(tables);
    vm::VerdictEvaluator verdicts(c);
    auto s = make_strategy("min_cost", tables);
    auto bits =
        verdicts.evaluate(std::vector<model::Value>{70, 3}, std::vector<model::Value>{60, 1});
    FastResult unlimited = fast.play(bits, {kUnlimitedBudget, kUnlimitedBudget}, *s, *s);
    CHECK(unlimited.winner == Role::Pro);
    CHECK(unlimited.end == EndKind::Convinced);
    CHECK(unlimited.moves == 5);
    FastResult tight = fast.play(bits, {4, kUnlimitedBudget}, *s, *s);
    CHECK(tight.winner == Role::Opp);
    CHECK(tight.end == EndKind::Conceded);
}
