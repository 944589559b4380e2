// The experiment context under threads: several Workers over one shared Context, each taking a
// share of the pairs, give exactly the single-threaded results (run under ThreadSanitizer by
// `make test-tsan`).

#include "culture/agents/population.h"
#include "culture/experiment/experiment.h"
#include "culture/random/random_culture.h"

#include <doctest/doctest.h>
#include <stdexcept>
#include <thread>

using namespace culture;

namespace {

constexpr std::size_t kAgents = 10;
constexpr std::size_t kBudgets = 21;

// Everything computed for one ordered pair, with every strategy.
struct PairResults {
    experiment::Role omega = experiment::Role::Pro;
    std::vector<experiment::FastResult> swept;        // strategy-major, kBudgets each
    std::vector<experiment::FastResult> unrestricted; // one per strategy
    std::vector<experiment::FastResult> played;       // budget 7, one per strategy
    friend bool operator==(const PairResults&, const PairResults&) = default;
};

PairResults compute(experiment::Worker& w, const model::Agent& pro, const model::Agent& opp,
                    std::uint64_t seed) {
    const experiment::Context& ctx = w.context();
    PairResults r;
    std::vector<base::Word> bits(ctx.words());
    w.verdicts(pro.values, opp.values, bits);
    r.omega = w.omega(bits);
    std::vector<experiment::FastResult> results(kBudgets);
    const experiment::Descriptions both{pro.values, opp.values};
    for (const std::string& name : ctx.strategy_names()) {
        const experiment::Strategy& s = ctx.strategy(name);
        w.sweep(bits, s, s, seed, results, both);
        r.swept.insert(r.swept.end(), results.begin(), results.end());
        r.unrestricted.push_back(w.play_unrestricted(bits, s, s, seed, both));
        r.played.push_back(w.play(bits, {7, 7}, s, s, seed, both));
    }
    return r;
}

} // namespace

TEST_CASE("threaded workers over one context give the single-threaded results") {
    const model::Culture culture = random::random_culture(3);
    const auto population =
        std::get<std::vector<model::Agent>>(agents::draw_population(culture, kAgents, 9, 0));
    const experiment::Context ctx(culture);
    REQUIRE(ctx.strategy_names().size() >= 7);

    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < kAgents; ++i) {
        for (std::size_t j = 0; j < kAgents; ++j) {
            if (i != j) {
                pairs.emplace_back(i, j);
            }
        }
    }
    std::vector<PairResults> single(pairs.size());
    {
        experiment::Worker w(ctx);
        for (std::size_t p = 0; p < pairs.size(); ++p) {
            single[p] = compute(w, population[pairs[p].first], population[pairs[p].second], p);
        }
    }
    bool some_pro = false, some_opp = false;
    for (const PairResults& r : single) {
        some_pro = some_pro || r.omega == experiment::Role::Pro;
        some_opp = some_opp || r.omega == experiment::Role::Opp;
    }
    CHECK(some_pro); // the comparison below is not between constant results
    CHECK(some_opp);

    constexpr std::size_t kThreads = 4;
    std::vector<PairResults> threaded(pairs.size());
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < kThreads; ++t) {
        threads.emplace_back([&, t] {
            experiment::Worker w(ctx);
            // Interleaved shares, so that every thread works while the others do.
            for (std::size_t p = t; p < pairs.size(); p += kThreads) {
                threaded[p] =
                    compute(w, population[pairs[p].first], population[pairs[p].second], p);
            }
        });
    }
    for (std::thread& t : threads) {
        t.join();
    }
    for (std::size_t p = 0; p < pairs.size(); ++p) {
        CHECK(threaded[p] == single[p]);
    }
}

TEST_CASE("the context rejects what it cannot build") {
    const model::Culture culture = random::random_culture(4);
    CHECK_THROWS_AS(experiment::Context(culture, std::nullopt, {"no_such_strategy"}),
                    std::invalid_argument);
    CHECK_THROWS_AS(experiment::Context(culture, model::ArgumentId{1}), std::invalid_argument);
    const experiment::Context ctx(culture, std::nullopt, {"min_cost"});
    CHECK(ctx.strategy("min_cost").name() == "min_cost");
    CHECK_THROWS_AS(ctx.strategy("random"), std::invalid_argument);
    model::Culture no_motion;
    CHECK_THROWS_AS(experiment::Context{no_motion}, std::invalid_argument);
}

TEST_CASE("the worker's verdict bits are the evaluator's, omega agrees with the oracle") {
    const model::Culture culture = random::random_culture(5);
    const auto population =
        std::get<std::vector<model::Agent>>(agents::draw_population(culture, 4, 2, 0));
    const experiment::Context ctx(culture, std::nullopt, {"defensive"});
    experiment::Worker w(ctx);
    vm::VerdictEvaluator evaluator(culture);
    dialogue::ObjectiveOracle oracle(ctx.tables());
    for (const model::Agent& p : population) {
        for (const model::Agent& o : population) {
            const std::vector<base::Word> expected = evaluator.evaluate(p.values, o.values);
            const std::span<const base::Word> bits = w.verdicts(p.values, o.values);
            CHECK(std::vector<base::Word>(bits.begin(), bits.end()) == expected);
            CHECK(w.omega(bits) == oracle.outcome(p.values, o.values, ctx.opening()));
        }
    }
}
