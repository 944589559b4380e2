// The per-trial computation of a study (engine.h). Per trial:
//   1. setup     the culture (random studies: generated from the trial's seed), the experiment
//                context (tables, strategies) and the agents (agents::draw_population);
//   2. verdicts  the verifier bits of every ordered pair (one Worker per thread);
//   3. GT        omega of every ordered pair;
//   4. dialogues every unordered pair {j, k} in both role orders, per strategy: the budget
//                sweep (or, for the audit, one dialogue per budget) and the unrestricted
//                dialogue, folded into per-thread counters: l_SL (conceded), l_OL (winner !=
//                omega), the precedence-graph comparison c1/c2/c3 against GT, flips, the
//                privacy cost of the unrestricted dialogue; tournaments play every strategy
//                pair instead.
// Seeds (the one rule, culture/base/seeds.h): the culture of trial t and every dialogue's
// random-strategy seed are pure functions of (run seed, trial, pair, strategy), never of the
// thread that computes them; per-thread counts
// are integer sums, added in thread order. So any thread count gives the same rows.

#include "engine.h"

#include "culture/agents/population.h"
#include "culture/base/error.h"
#include "culture/base/rng.h"
#include "culture/base/seeds.h"
#include "culture/experiment/experiment.h"
#include "culture/model/serialize.h"
#include "culture/random/random_culture.h"

#include <chrono>
#include <fmt/format.h>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <xxhash.h>

namespace culture::study {

namespace {

using dialogue::EndKind;
using dialogue::FastResult;
using model::Role;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

std::uint64_t name_hash(const std::string& name) {
    return XXH3_64bits(name.data(), name.size());
}

// Counters of a budget row and of a match (the store's columns are named in collect()).
enum Count : std::size_t {
    kDialogues,
    kConceded,
    kWrong,
    kProWins,
    kC1,
    kC2,
    kC3,
    kReArcs,
    kFlips,
    kDiffersUnlimited,
    kCounts
};
enum MatchCount : std::size_t { kMDialogues, kMProWins, kMConceded, kMWrong, kMatchCounts };

// +1: an arc j -> k (j wins in both roles), -1: k -> j, 0: none.
int arc(Role j_as_pro, Role k_as_pro) {
    if (j_as_pro == Role::Pro && k_as_pro == Role::Opp) {
        return 1;
    }
    if (k_as_pro == Role::Pro && j_as_pro == Role::Opp) {
        return -1;
    }
    return 0;
}

// Per-thread counters of one trial.
struct Tally {
    std::int64_t gt_pro = 0, gt_arcs = 0;
    std::vector<std::int64_t> budgets; // [strategy][row][Count]
    // [strategy]: dialogues per privacy cost. Sparse: a culture's costs may reach 2^31 - 1, and
    // a dense histogram up to the largest cost seen took gigabytes (bad_alloc at cost 4e8).
    std::vector<std::map<std::int32_t, std::int64_t>> privacy;
    std::vector<std::int64_t> audit;   // [strategy][row][argument][2]
    std::vector<std::int64_t> matches; // [pro][opp][MatchCount]

    void reset(std::size_t strategies, std::size_t rows, std::size_t arguments, bool audit_on,
               bool tournament) {
        gt_pro = gt_arcs = 0;
        budgets.assign(tournament ? 0 : strategies * rows * kCounts, 0);
        privacy.assign(tournament ? 0 : strategies, {});
        audit.assign(audit_on ? strategies * rows * arguments * 2 : 0, 0);
        matches.assign(tournament ? strategies * strategies * kMatchCounts : 0, 0);
    }
    void add_privacy(std::size_t s, std::int32_t cost) { ++privacy[s][std::max(cost, 0)]; }
};

} // namespace

struct Engine::Impl {
    const StudyOptions& o;
    const model::Culture* fixed;
    Pool& pool;
    std::size_t strategies;
    std::vector<std::uint64_t> strategy_hash;
    std::size_t rows;       // budget rows: LO..HI then unlimited (random/culture kinds)
    std::size_t sweep_size; // results of a sweep: budgets 0..HI
    bool audit_on, tournament;
    results::RunInfo schema; // the tables rows are built through (study_tables)

    // Per trial.
    std::optional<model::Culture> generated;
    std::unique_ptr<experiment::Context> context;
    std::vector<model::Agent> agents;
    std::vector<base::Word> verdicts; // [pro * n + opp][word]
    std::vector<Role> omega;          // [pro * n + opp]
    std::uint32_t words = 0;

    // Per thread.
    std::vector<std::unique_ptr<experiment::Worker>> workers;
    std::vector<Tally> tallies;
    std::vector<std::vector<FastResult>> scratch; // [thread]: 2 sweeps

    Impl(const StudyOptions& options, const model::Culture* culture, Pool& p)
        : o(options), fixed(culture), pool(p), strategies(options.strategies.size()),
          rows(options.unrestricted
                   ? 1
                   : static_cast<std::size_t>(options.budget_hi - options.budget_lo + 2)),
          sweep_size(options.unrestricted ? 0 : static_cast<std::size_t>(options.budget_hi + 1)),
          audit_on(options.kind == Kind::Culture), tournament(options.kind == Kind::Tournament),
          workers(p.size()), tallies(p.size()), scratch(p.size()) {
        schema.kind = kind_name(options.kind);
        schema.tables = study_tables(options.kind);
        for (const std::string& s : options.strategies) {
            strategy_hash.push_back(name_hash(s));
        }
    }

    // The seeding rule (culture/base/seeds.h): Dialogue stream of the trial, proponent, then
    // opponent, then the strategy's name hash (tournaments: the opponent's strategy after it).
    static std::uint64_t dialogue_seed(std::uint64_t trial_seed, std::size_t pro, std::size_t opp,
                                       std::uint64_t strategy) {
        const std::uint64_t s = base::stream_seed(trial_seed, base::TrialStream::Dialogue, pro);
        return base::derive_seed(base::derive_seed(s, opp), strategy);
    }

    const base::Word* pair_bits(std::size_t pro, std::size_t opp) const {
        return &verdicts[(pro * agents.size() + opp) * words];
    }

    void setup(std::int64_t trial) {
        const auto t = static_cast<std::uint64_t>(trial);
        const model::Culture* culture = fixed;
        if (culture == nullptr) {
            for (auto& w : workers) {
                w.reset();
            }
            context.reset(); // refers to the previous trial's culture
            random::RandomCultureOptions ro;
            ro.convention = o.convention;
            ro.arguments = static_cast<std::uint32_t>(o.arguments);
            ro.attack_samples = static_cast<std::uint32_t>(o.attacks);
            generated.emplace(random::random_culture(
                base::stream_seed(base::trial_seed(o.seed, t), base::TrialStream::Culture), ro));
            culture = &*generated;
        }
        if (!context || fixed == nullptr) { // a random study has a new culture every trial
            for (auto& w : workers) {
                w.reset(); // workers refer to the context: drop them first
            }
            context.reset();
            context = std::make_unique<experiment::Context>(*culture, std::nullopt, o.strategies);
        }
        auto drawn =
            agents::draw_population(*culture, static_cast<std::size_t>(o.agents), o.seed, t);
        if (auto* e = std::get_if<agents::SpecError>(&drawn)) {
            throw base::InputError("drawing the agents: " + e->message);
        }
        agents = std::get<std::vector<model::Agent>>(std::move(drawn));
        words = context->words();
        const std::size_t n = agents.size();
        verdicts.assign(n * n * words, 0);
        omega.assign(n * n, Role::Opp);
        const std::size_t args = culture->arguments.size();
        for (std::size_t th = 0; th < workers.size(); ++th) {
            if (!workers[th]) {
                workers[th] = std::make_unique<experiment::Worker>(*context);
            }
            tallies[th].reset(strategies, rows, args, audit_on, tournament);
            scratch[th].resize(2 * std::max<std::size_t>(sweep_size, 1));
        }
    }

    void compute_verdicts() {
        const auto n = static_cast<std::int64_t>(agents.size());
        pool.run(n, [&](unsigned th, std::int64_t j) {
            experiment::Worker& w = *workers[th];
            const auto pro = static_cast<std::size_t>(j);
            for (std::size_t opp = 0; opp < agents.size(); ++opp) {
                if (opp != pro) {
                    w.verdicts(agents[pro].values, agents[opp].values,
                               {&verdicts[(pro * agents.size() + opp) * words], words});
                }
            }
        });
    }

    void compute_ground_truth() {
        const auto n = static_cast<std::int64_t>(agents.size());
        pool.run(n, [&](unsigned th, std::int64_t j) {
            experiment::Worker& w = *workers[th];
            Tally& tally = tallies[th];
            const auto pro = static_cast<std::size_t>(j);
            for (std::size_t opp = 0; opp < agents.size(); ++opp) {
                if (opp == pro) {
                    continue;
                }
                const Role r = w.omega({pair_bits(pro, opp), words});
                omega[pro * agents.size() + opp] = r;
                tally.gt_pro += r == Role::Pro;
            }
        });
        // Arcs of the ground-truth precedence graph (cheap; read by the dialogue phase too).
        for (std::size_t j = 0; j < agents.size(); ++j) {
            for (std::size_t k = j + 1; k < agents.size(); ++k) {
                tallies[0].gt_arcs +=
                    arc(omega[j * agents.size() + k], omega[k * agents.size() + j]) != 0;
            }
        }
    }

    // The audit of the dialogue worker `th` played last (experiment::Worker::audit_last).
    void audit_dialogue(unsigned th, std::size_t s, std::size_t row, const FastResult& r,
                        const base::Word* bits) {
        const std::size_t args = context->culture().arguments.size();
        workers[th]->audit_last(r, bits,
                                {&tallies[th].audit[(s * rows + row) * args * 2], args * 2});
    }

    void pair_dialogues(unsigned th, std::size_t j, std::size_t k, std::uint64_t trial_seed) {
        experiment::Worker& w = *workers[th];
        Tally& tally = tallies[th];
        const std::size_t n = agents.size();
        const std::span<const base::Word> bj(pair_bits(j, k), words), bk(pair_bits(k, j), words);
        const Role gj = omega[j * n + k], gk = omega[k * n + j];
        const int gt_arc = arc(gj, gk);
        const dialogue::Descriptions dj{agents[j].values, agents[k].values};
        const dialogue::Descriptions dk{agents[k].values, agents[j].values};
        std::span<FastResult> ra(scratch[th].data(), sweep_size);
        std::span<FastResult> rb(scratch[th].data() + sweep_size, sweep_size);
        const std::size_t lo = static_cast<std::size_t>(o.budget_lo);
        for (std::size_t s = 0; s < strategies; ++s) {
            const dialogue::Strategy& st = context->strategy(o.strategies[s]);
            const std::uint64_t sj = dialogue_seed(trial_seed, j, k, strategy_hash[s]);
            const std::uint64_t sk = dialogue_seed(trial_seed, k, j, strategy_hash[s]);
            // The unrestricted dialogues: the privacy cost each needs is the larger spending.
            const FastResult ua = w.play_unrestricted(bj, st, st, sj, dj);
            if (audit_on) {
                audit_dialogue(th, s, rows - 1, ua, bj.data());
            }
            const FastResult ub = w.play_unrestricted(bk, st, st, sk, dk);
            if (audit_on) {
                audit_dialogue(th, s, rows - 1, ub, bk.data());
            }
            tally.add_privacy(s, std::max(ua.spent[0], ua.spent[1]));
            tally.add_privacy(s, std::max(ub.spent[0], ub.spent[1]));
            if (sweep_size > 0 && !audit_on) {
                w.sweep(bj, st, st, sj, ra, dj);
                w.sweep(bk, st, st, sk, rb, dk);
            }
            std::int64_t* counts = &tally.budgets[s * rows * kCounts];
            const FastResult* prev_a = nullptr;
            const FastResult* prev_b = nullptr;
            for (std::size_t row = 0; row < rows; ++row) {
                const bool unlimited = row + 1 == rows;
                if (!unlimited && audit_on) {
                    // The audit needs each budget's own dialogue path: play them one by one.
                    const auto g = static_cast<std::int32_t>(lo + row);
                    ra[lo + row] = w.play(bj, {g, g}, st, st, sj, dj);
                    audit_dialogue(th, s, row, ra[lo + row], bj.data());
                    rb[lo + row] = w.play(bk, {g, g}, st, st, sk, dk);
                    audit_dialogue(th, s, row, rb[lo + row], bk.data());
                }
                const FastResult& a = unlimited ? ua : ra[lo + row];
                const FastResult& b = unlimited ? ub : rb[lo + row];
                std::int64_t* c = counts + row * kCounts;
                c[kDialogues] += 2;
                c[kConceded] += (a.end == EndKind::Conceded) + (b.end == EndKind::Conceded);
                c[kWrong] += (a.winner != gj) + (b.winner != gk);
                c[kProWins] += (a.winner == Role::Pro) + (b.winner == Role::Pro);
                const int re_arc = arc(a.winner, b.winner);
                c[kReArcs] += re_arc != 0;
                if (re_arc == 0 && gt_arc == 0) {
                    ++c[kC3];
                } else if (re_arc == -gt_arc) {
                    ++c[kC1];
                } else if (re_arc != gt_arc) {
                    ++c[kC2];
                }
                if (prev_a != nullptr) {
                    c[kFlips] += (a.winner != prev_a->winner) + (b.winner != prev_b->winner);
                }
                c[kDiffersUnlimited] += (a.winner != ua.winner) + (b.winner != ub.winner);
                prev_a = &a;
                prev_b = &b;
            }
        }
    }

    void match_dialogues(unsigned th, std::size_t j, std::uint64_t trial_seed) {
        experiment::Worker& w = *workers[th];
        Tally& tally = tallies[th];
        const std::size_t n = agents.size();
        for (std::size_t k = 0; k < n; ++k) {
            if (k == j) {
                continue;
            }
            const std::span<const base::Word> bits(pair_bits(j, k), words);
            const Role g = omega[j * n + k];
            const dialogue::Descriptions d{agents[j].values, agents[k].values};
            for (std::size_t sp = 0; sp < strategies; ++sp) {
                const dialogue::Strategy& pro = context->strategy(o.strategies[sp]);
                for (std::size_t so = 0; so < strategies; ++so) {
                    const dialogue::Strategy& opp = context->strategy(o.strategies[so]);
                    const std::uint64_t seed = base::derive_seed(
                        dialogue_seed(trial_seed, j, k, strategy_hash[sp]), strategy_hash[so]);
                    const FastResult r =
                        w.play(bits, {o.pro_budget, o.opp_budget}, pro, opp, seed, d);
                    std::int64_t* c = &tally.matches[(sp * strategies + so) * kMatchCounts];
                    c[kMDialogues] += 1;
                    c[kMProWins] += r.winner == Role::Pro;
                    c[kMConceded] += r.end == EndKind::Conceded;
                    c[kMWrong] += r.winner != g;
                }
            }
        }
    }

    void compute_dialogues(std::int64_t trial) {
        const std::uint64_t trial_seed =
            base::trial_seed(o.seed, static_cast<std::uint64_t>(trial));
        const auto n = static_cast<std::int64_t>(agents.size());
        if (tournament) {
            pool.run(n, [&](unsigned th, std::int64_t j) {
                match_dialogues(th, static_cast<std::size_t>(j), trial_seed);
            });
            return;
        }
        // Row j plays the pairs {j, k > j}: rows shrink, the pool's small blocks balance them.
        pool.run(n, [&](unsigned th, std::int64_t j) {
            for (auto k = static_cast<std::size_t>(j) + 1; k < agents.size(); ++k) {
                pair_dialogues(th, static_cast<std::size_t>(j), k, trial_seed);
            }
        });
    }

    results::UnitRows collect(std::int64_t trial) {
        results::UnitRows out(schema, trial);
        const model::Culture& c = context->culture();
        Tally total;
        total.reset(strategies, rows, c.arguments.size(), audit_on, tournament);
        for (const Tally& t : tallies) {
            total.gt_pro += t.gt_pro;
            total.gt_arcs += t.gt_arcs;
            for (std::size_t i = 0; i < t.budgets.size(); ++i) {
                total.budgets[i] += t.budgets[i];
            }
            for (std::size_t i = 0; i < t.audit.size(); ++i) {
                total.audit[i] += t.audit[i];
            }
            for (std::size_t i = 0; i < t.matches.size(); ++i) {
                total.matches[i] += t.matches[i];
            }
            for (std::size_t s = 0; s < t.privacy.size(); ++s) {
                for (const auto& [cost, n] : t.privacy[s]) {
                    total.privacy[s][cost] += n;
                }
            }
        }
        const auto n = static_cast<std::int64_t>(agents.size());
        const auto hash = static_cast<std::int64_t>(fixed != nullptr ? 0 : model::content_hash(c));
        auto size = [](std::size_t v) { return static_cast<std::int64_t>(v); };
        out.row("trials")
            .set("trial", trial)
            .set("arguments", size(c.arguments.size()))
            .set("nodes", size(c.nodes.size()))
            .set("attacks", size(c.attacks.size()))
            .set("culture_hash", hash)
            .set("pairs", n * (n - 1))
            .set("gt_pro", total.gt_pro)
            .set("gt_arcs", total.gt_arcs);
        auto budget_of = [&](std::size_t row) -> std::int64_t {
            return row + 1 == rows ? -1 : o.budget_lo + static_cast<std::int64_t>(row);
        };
        if (tournament) {
            for (std::size_t sp = 0; sp < strategies; ++sp) {
                for (std::size_t so = 0; so < strategies; ++so) {
                    const std::int64_t* cnt = &total.matches[(sp * strategies + so) * kMatchCounts];
                    out.row("matches")
                        .set("trial", trial)
                        .set("pro", size(sp))
                        .set("opp", size(so))
                        .set("dialogues", cnt[kMDialogues])
                        .set("pro_wins", cnt[kMProWins])
                        .set("conceded", cnt[kMConceded])
                        .set("wrong", cnt[kMWrong]);
                }
            }
            out.finish();
            return out;
        }
        for (std::size_t s = 0; s < strategies; ++s) {
            for (std::size_t row = 0; row < rows; ++row) {
                const std::int64_t* cnt = &total.budgets[(s * rows + row) * kCounts];
                out.row("budgets")
                    .set("trial", trial)
                    .set("strategy", size(s))
                    .set("budget", budget_of(row))
                    .set("dialogues", cnt[kDialogues])
                    .set("conceded", cnt[kConceded])
                    .set("wrong", cnt[kWrong])
                    .set("pro_wins", cnt[kProWins])
                    .set("c1", cnt[kC1])
                    .set("c2", cnt[kC2])
                    .set("c3", cnt[kC3])
                    .set("re_arcs", cnt[kReArcs])
                    .set("flips", cnt[kFlips])
                    .set("differs_unlimited", cnt[kDiffersUnlimited]);
            }
            for (const auto& [cost, dialogues] : total.privacy[s]) { // ascending cost, none empty
                out.row("privacy")
                    .set("trial", trial)
                    .set("strategy", size(s))
                    .set("cost", cost)
                    .set("dialogues", dialogues);
            }
        }
        if (audit_on) {
            const std::size_t args = c.arguments.size();
            for (std::size_t s = 0; s < strategies; ++s) {
                for (std::size_t row = 0; row < rows; ++row) {
                    for (std::size_t arg = 0; arg < args; ++arg) {
                        const std::int64_t* cnt = &total.audit[((s * rows + row) * args + arg) * 2];
                        if (cnt[0] != 0 || cnt[1] != 0) {
                            out.row("audit")
                                .set("trial", trial)
                                .set("strategy", size(s))
                                .set("budget", budget_of(row))
                                .set("argument", size(arg))
                                .set("unaffordable", cnt[0])
                                .set("decided", cnt[1]);
                        }
                    }
                }
            }
        }
        out.finish();
        return out;
    }
};

Engine::Engine(const StudyOptions& options, const model::Culture* culture, Pool& pool)
    : impl_(new Impl(options, culture, pool)) {}

Engine::~Engine() {
    delete impl_;
}

results::UnitRows Engine::run(std::int64_t trial) {
    Impl& m = *impl_;
    auto start = Clock::now();
    m.setup(trial);
    times_.setup += since(start);
    start = Clock::now();
    m.compute_verdicts();
    times_.verdicts += since(start);
    start = Clock::now();
    m.compute_ground_truth();
    times_.ground_truth += since(start);
    start = Clock::now();
    m.compute_dialogues(trial);
    times_.dialogues += since(start);
    return m.collect(trial);
}

} // namespace culture::study
