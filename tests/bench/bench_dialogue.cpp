// Dialogue throughput on the paper's random cultures (50 arguments, ~200 expanded nodes, 50
// agents, all 2,450 ordered pairs, budgets 0..60), and a comparison of the strategies.
//
//   bench_dialogue [--cultures N] [--repeats R]
//
// Prints medians over R repeats of: verifier-bitset precomputation per pair, dialogues per
// second with FastDialogue::play (one dialogue per budget), and the effective rate of
// FastDialogue::sweep (all 61 budgets of a pair at once, sharing prefixes where exact). Then,
// over N random cultures, per strategy: the share of dialogues conceded for budget (subjective
// unfairness, l_SL) and the share whose winner differs from the objective outcome (l_OL).

#include "culture/agents/population.h"
#include "culture/experiment/experiment.h"
#include "culture/random/random_culture.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace culture;
using namespace culture::dialogue;

namespace {

constexpr int kBudgets = 61;
constexpr std::size_t kAgents = 50;
const char* const kStrategies[] = {"random",    "min_cost", "offensive", "defensive",
                                   "cornering", "prudent",  "assured"};

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

struct Trial {
    model::Culture culture;
    std::vector<model::Agent> agents;
    std::vector<Word> verdicts; // pairs x words, pair = i * kAgents + j
    std::uint32_t words = 0;
    const Word* pair(std::size_t i, std::size_t j) const {
        return &verdicts[(i * kAgents + j) * words];
    }
};

// The culture of trial `seed` and its population (trial `seed` of run 1).
Trial make_trial(std::uint64_t seed) {
    Trial t{random::random_culture(seed), {}, {}, 0};
    t.agents =
        std::get<std::vector<model::Agent>>(agents::draw_population(t.culture, kAgents, 1, seed));
    return t;
}

// Every ordered pair's verifier bits, by the worker.
void precompute(Trial& t, experiment::Worker& worker, double* precompute_seconds) {
    t.words = worker.context().words();
    t.verdicts.assign(kAgents * kAgents * t.words, 0);
    auto start = Clock::now();
    for (std::size_t i = 0; i < kAgents; ++i) {
        for (std::size_t j = 0; j < kAgents; ++j) {
            if (i != j) {
                worker.verdicts(t.agents[i].values, t.agents[j].values,
                                {&t.verdicts[(i * kAgents + j) * t.words], t.words});
            }
        }
    }
    if (precompute_seconds != nullptr) {
        *precompute_seconds = seconds_since(start);
    }
}

void throughput(int repeats) {
    double precompute_time = 0;
    Trial t = make_trial(1);
    const experiment::Context ctx(t.culture);
    experiment::Worker fast(ctx);
    precompute(t, fast, &precompute_time);
    std::printf("culture: %zu arguments, %zu expanded nodes, %zu expanded attacks\n",
                t.culture.arguments.size(), t.culture.nodes.size(), t.culture.node_attacks.size());
    std::printf("verifier bitsets: %.0f ns per ordered pair\n",
                precompute_time * 1e9 / double(kAgents * (kAgents - 1)));
    std::printf("%-10s %14s %14s %10s %12s\n", "strategy", "play/s", "sweep eff./s", "played%",
                "mean moves");
    for (const char* name : kStrategies) {
        const Strategy* strategy = &ctx.strategy(name);
        std::vector<double> play_rates, sweep_rates;
        double played_share = 0, mean_moves = 0;
        for (int r = 0; r < repeats; ++r) {
            std::uint64_t moves = 0, dialogues = 0;
            auto start = Clock::now();
            for (std::size_t i = 0; i < kAgents; ++i) {
                for (std::size_t j = 0; j < kAgents; ++j) {
                    if (i == j) {
                        continue;
                    }
                    std::span<const Word> bits(t.pair(i, j), t.words);
                    for (std::int32_t g = 0; g < kBudgets; ++g) {
                        moves += fast.play(bits, {g, g}, *strategy, *strategy, i * kAgents + j,
                                           {t.agents[i].values, t.agents[j].values})
                                     .moves;
                        ++dialogues;
                    }
                }
            }
            play_rates.push_back(double(dialogues) / seconds_since(start));
            mean_moves = double(moves) / double(dialogues);
            std::vector<FastResult> results(kBudgets);
            std::uint64_t played = 0;
            start = Clock::now();
            for (std::size_t i = 0; i < kAgents; ++i) {
                for (std::size_t j = 0; j < kAgents; ++j) {
                    if (i != j) {
                        played += fast.sweep({t.pair(i, j), t.words}, *strategy, *strategy,
                                             i * kAgents + j, results,
                                             {t.agents[i].values, t.agents[j].values});
                    }
                }
            }
            sweep_rates.push_back(double(dialogues) / seconds_since(start));
            played_share = 100.0 * double(played) / double(dialogues);
        }
        std::printf("%-10s %14.0f %14.0f %9.1f%% %12.2f\n", name, median(play_rates),
                    median(sweep_rates), played_share, mean_moves);
    }
}

void compare(int cultures) {
    constexpr std::size_t kCount = std::size(kStrategies);
    // [strategy][budget]
    std::vector<std::vector<std::uint64_t>> conceded(kCount, std::vector<std::uint64_t>(kBudgets));
    std::vector<std::vector<std::uint64_t>> wrong(kCount, std::vector<std::uint64_t>(kBudgets));
    std::vector<std::uint64_t> wrong_unlimited(kCount), pro_unlimited(kCount);
    std::uint64_t pairs = 0, omega_pro = 0;
    for (int c = 0; c < cultures; ++c) {
        Trial t = make_trial(1000 + static_cast<std::uint64_t>(c));
        const experiment::Context ctx(t.culture);
        experiment::Worker fast(ctx);
        precompute(t, fast, nullptr);
        std::vector<const Strategy*> strategies;
        for (const char* name : kStrategies) {
            strategies.push_back(&ctx.strategy(name));
        }
        std::vector<FastResult> results(kBudgets);
        for (std::size_t i = 0; i < kAgents; ++i) {
            for (std::size_t j = 0; j < kAgents; ++j) {
                if (i == j) {
                    continue;
                }
                std::span<const Word> bits(t.pair(i, j), t.words);
                Role omega = fast.omega(bits);
                ++pairs;
                omega_pro += omega == Role::Pro;
                for (std::size_t s = 0; s < kCount; ++s) {
                    Descriptions both{t.agents[i].values, t.agents[j].values};
                    fast.sweep(bits, *strategies[s], *strategies[s], i * kAgents + j, results,
                               both);
                    for (int g = 0; g < kBudgets; ++g) {
                        const FastResult& r = results[static_cast<std::size_t>(g)];
                        conceded[s][static_cast<std::size_t>(g)] += r.end == EndKind::Conceded;
                        wrong[s][static_cast<std::size_t>(g)] += r.winner != omega;
                    }
                    FastResult u = fast.play_unrestricted(bits, *strategies[s], *strategies[s],
                                                          i * kAgents + j, both);
                    wrong_unlimited[s] += u.winner != omega;
                    pro_unlimited[s] += u.winner == Role::Pro;
                }
            }
        }
    }
    std::printf("\nstrategy comparison: %d random cultures x %zu ordered pairs, budgets 0..%d\n",
                cultures, kAgents * (kAgents - 1), kBudgets - 1);
    std::printf(
        "share of dialogues conceded for budget (l_SL) | winner differs from omega (l_OL)\n");
    std::printf("%-10s", "budget");
    const int shown[] = {0, 5, 10, 15, 20, 30, 40, 60};
    for (int g : shown) {
        std::printf(" %5d", g);
    }
    std::printf("   mean | ");
    for (int g : shown) {
        std::printf(" %5d", g);
    }
    std::printf("   mean  unlim  pro-wins(unlim)\n");
    for (std::size_t s = 0; s < kCount; ++s) {
        std::printf("%-10s", kStrategies[s]);
        double sum = 0;
        for (int g = 0; g < kBudgets; ++g) {
            sum += double(conceded[s][static_cast<std::size_t>(g)]) / double(pairs);
        }
        for (int g : shown) {
            std::printf(" %5.3f", double(conceded[s][static_cast<std::size_t>(g)]) / double(pairs));
        }
        std::printf("  %5.3f | ", sum / kBudgets);
        sum = 0;
        for (int g = 0; g < kBudgets; ++g) {
            sum += double(wrong[s][static_cast<std::size_t>(g)]) / double(pairs);
        }
        for (int g : shown) {
            std::printf(" %5.3f", double(wrong[s][static_cast<std::size_t>(g)]) / double(pairs));
        }
        std::printf("  %5.3f  %5.3f  %5.3f\n", sum / kBudgets,
                    double(wrong_unlimited[s]) / double(pairs),
                    double(pro_unlimited[s]) / double(pairs));
    }
    std::printf("objective outcome omega = pro in %.3f of the pairs\n",
                double(omega_pro) / double(pairs));
}

} // namespace

int main(int argc, char** argv) {
    int cultures = 10;
    int repeats = 5;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--cultures") == 0) {
            cultures = std::atoi(argv[i + 1]);
        } else if (std::strcmp(argv[i], "--repeats") == 0) {
            repeats = std::atoi(argv[i + 1]);
        } else {
            std::fprintf(stderr, "usage: bench_dialogue [--cultures N] [--repeats R]\n");
            return 2;
        }
    }
    throughput(std::max(repeats, 1));
    compare(std::max(cultures, 1));
    return 0;
}
