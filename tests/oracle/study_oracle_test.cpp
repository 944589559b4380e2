// Correctness oracle of the study engine (runtime/study/src/engine.cpp): every count that the
// random, culture and tournament kinds store is recomputed here from first principles and
// compared with the store.
//
// The reference is written independently of the engine. It never touches the experiment
// Worker, the verifier bitsets, the fast dialogue, the budget sweep or the per-thread tallies:
// every dialogue is played on its own, move by move, by the knowledge-based
// dialogue::Dialogue (verifiers run on the VM against the mover's knowledge), one budget at a
// time; omega comes from dialogue::ObjectiveOracle on the two descriptions; the precedence
// graphs are sets of arcs compared as sets. What it shares with the engine is only what
// defines a study's input: the random culture generator, the population drawer and the seed
// rule (seeds below, as runtime/study/README.md states them).

#include "culture/agents/population.h"
#include "culture/base/rng.h"
#include "culture/compiler/compile.h"
#include "culture/dialogue/dialogue.h"
#include "culture/dialogue/objective.h"
#include "culture/dialogue/strategy.h"
#include "culture/model/serialize.h"
#include "culture/random/random_culture.h"
#include "culture/results/store.h"
#include "culture/study/study.h"

#include <cstdlib>
#include <doctest/doctest.h>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <unistd.h>
#include <vector>
#define XXH_INLINE_ALL // the strategy-name hash of the seed rule, header-only
#include <xxhash.h>

using namespace culture;
using dialogue::EndKind;
using model::Role;

namespace {

// ---- The study's inputs: the seed rule of runtime/study/README.md. ----

std::uint64_t trial_seed(std::uint64_t run_seed, std::int64_t trial) {
    return base::derive_seed(run_seed, static_cast<std::uint64_t>(trial));
}
std::uint64_t culture_seed(std::uint64_t run_seed, std::int64_t trial) {
    return base::derive_seed(trial_seed(run_seed, trial), ~std::uint64_t{0});
}
std::uint64_t strategy_name_hash(const std::string& name) {
    return XXH3_64bits(name.data(), name.size());
}
// The random strategy's seed of the dialogue with `pro` against `opp`.
std::uint64_t dialogue_seed(std::uint64_t run_seed, std::int64_t trial, std::size_t pro,
                            std::size_t opp, std::uint64_t strategy_tag) {
    const std::uint64_t s =
        base::derive_seed(trial_seed(run_seed, trial), (std::uint64_t{1} << 62) | pro);
    return base::derive_seed(base::derive_seed(s, opp), strategy_tag);
}

// ---- Tables as they are compared: key columns -> (value column -> count). ----

using Key = std::vector<std::int64_t>;
using Table = std::map<Key, std::map<std::string, std::int64_t>>;

// A store table read by column name through the schema the store records (results::RowView),
// so the oracle depends on the columns' names, not on their order.
Table read_table(const results::Store& store, const std::string& name) {
    const results::TableSchema* schema = store.info().table(name);
    REQUIRE_MESSAGE(schema != nullptr, "the store has no table " << name);
    const std::vector<std::string> keys = schema->key_names();
    const std::vector<std::string> values = schema->value_names();
    Table out;
    store.for_each_row(name, [&](const results::RowView& row) {
        Key key;
        for (const std::string& k : keys) {
            key.push_back(row[k]);
        }
        auto& counts = out[key];
        for (const std::string& v : values) {
            counts[v] = row[v];
        }
    });
    return out;
}

// Compares every count; a row or column missing on one side counts as zero there (the engine
// leaves out all-zero rows of the sparse tables). Reports the first mismatches in full.
void compare(const std::string& table, const Table& expected, const Table& stored,
             const std::set<std::string>& may_be_zero) {
    std::set<Key> keys;
    for (const auto& [k, _] : expected) {
        keys.insert(k);
    }
    for (const auto& [k, _] : stored) {
        keys.insert(k);
    }
    static const std::map<std::string, std::int64_t> none;
    int reported = 0;
    std::int64_t mismatches = 0, compared = 0;
    for (const Key& k : keys) {
        auto e = expected.find(k);
        auto s = stored.find(k);
        const auto& erow = e == expected.end() ? none : e->second;
        const auto& srow = s == stored.end() ? none : s->second;
        std::set<std::string> columns;
        for (const auto& [c, _] : erow) {
            columns.insert(c);
        }
        for (const auto& [c, _] : srow) {
            columns.insert(c);
        }
        for (const std::string& c : columns) {
            const std::int64_t ev = erow.count(c) != 0 ? erow.at(c) : 0;
            const std::int64_t sv = srow.count(c) != 0 ? srow.at(c) : 0;
            ++compared;
            if (ev != sv) {
                ++mismatches;
                if (reported++ < 8) {
                    FAIL_CHECK(fmt::format("{} [{}] {}: the oracle counts {}, the store holds {}",
                                           table, fmt::join(k, ", "), c, ev, sv));
                }
            }
        }
    }
    INFO(table << ": " << compared << " counts compared");
    CHECK(mismatches == 0);
    CHECK(compared > 0);
    // Every column is exercised: a count that is zero everywhere would pass unchecked. A column
    // may hold hashes (culture_hash), whose sum overflows int64: the totals, printed for
    // debugging, wrap as unsigned sums; whether a column is exercised is its own flag.
    std::map<std::string, std::uint64_t> totals;
    std::map<std::string, bool> nonzero;
    for (const auto& [k, row] : expected) {
        for (const auto& [c, v] : row) {
            totals[c] += static_cast<std::uint64_t>(v);
            nonzero[c] = nonzero[c] || v != 0;
        }
    }
    for (const auto& [c, v] : totals) {
        if (std::getenv("ORACLE_TOTALS") != nullptr) {
            fmt::print("{}.{}: {}\n", table, c, static_cast<std::int64_t>(v));
        }
        if (may_be_zero.count(c) == 0) {
            CHECK_MESSAGE(nonzero[c], table << "." << c << " is zero in every row: not exercised");
        }
    }
}

struct TempDir {
    std::filesystem::path path;
    TempDir() {
        std::string tmpl =
            (std::filesystem::temp_directory_path() / "culture-oracle-XXXXXX").string();
        REQUIRE(mkdtemp(tmpl.data()) != nullptr);
        path = tmpl;
    }
    ~TempDir() { std::filesystem::remove_all(path); }
};

model::Culture load(const std::string& name) {
    compiler::CompileOutput out =
        compiler::compile_file(std::string(CULTURE_EXAMPLES_DIR) + "/" + name);
    REQUIRE(out.culture.has_value());
    return std::move(*out.culture);
}

// ---- The reference: one trial, played dialogue by dialogue. ----

struct TrialSetup {
    const model::Culture* culture;
    std::unique_ptr<dialogue::DialogueTables> tables;
    std::vector<std::unique_ptr<dialogue::Strategy>> strategies; // by the study's index
    std::vector<model::Agent> agents;
    std::vector<std::vector<Role>> omega; // [pro][opp]
};

TrialSetup set_up(const study::StudyOptions& o, const model::Culture& culture, std::int64_t trial) {
    TrialSetup t;
    t.culture = &culture;
    t.tables = std::make_unique<dialogue::DialogueTables>(culture);
    for (const std::string& name : o.strategies) {
        t.strategies.push_back(dialogue::make_strategy(name, *t.tables));
    }
    auto drawn = agents::draw_population(culture, static_cast<std::size_t>(o.agents), o.seed,
                                         static_cast<std::uint64_t>(trial));
    REQUIRE(std::holds_alternative<std::vector<model::Agent>>(drawn));
    t.agents = std::get<std::vector<model::Agent>>(std::move(drawn));
    dialogue::ObjectiveOracle oracle(*t.tables);
    const model::NodeId opening = t.tables->opening().value();
    const std::size_t n = t.agents.size();
    t.omega.assign(n, std::vector<Role>(n, Role::Opp));
    for (std::size_t p = 0; p < n; ++p) {
        for (std::size_t q = 0; q < n; ++q) {
            if (p != q) {
                t.omega[p][q] = oracle.outcome(t.agents[p].values, t.agents[q].values, opening);
            }
        }
    }
    return t;
}

// One dialogue from scratch. `legal_at_end`: the moves the player to move could still make
// when it ended (its legal moves, affordable or not), found by replaying the same moves with
// unlimited budgets and asking the dialogue for the mover's legal moves there.
struct Played {
    dialogue::Outcome outcome;
    std::vector<model::NodeId> legal_at_end;
};

Played play(const TrialSetup& t, std::size_t pro, std::size_t opp, std::int32_t pro_budget,
            std::int32_t opp_budget, const dialogue::Strategy& pro_strategy,
            const dialogue::Strategy& opp_strategy, std::uint64_t seed) {
    dialogue::DialogueConfig config;
    config.seed = seed;
    config.objective = false;
    dialogue::Dialogue d(*t.tables, dialogue::make_player(t.agents[pro], pro_budget, &pro_strategy),
                         dialogue::make_player(t.agents[opp], opp_budget, &opp_strategy), config);
    d.run();
    Played out{d.outcome(), {}};
    if (out.outcome.end == EndKind::Conceded && !out.outcome.moves.empty()) {
        dialogue::Dialogue replay(
            *t.tables, dialogue::make_player(t.agents[pro], dialogue::kUnlimitedBudget, nullptr),
            dialogue::make_player(t.agents[opp], dialogue::kUnlimitedBudget, nullptr), config);
        for (std::size_t m = 1; m < out.outcome.moves.size(); ++m) {
            REQUIRE_FALSE(replay.play(out.outcome.moves[m].node).has_value());
        }
        REQUIRE_FALSE(replay.ended());
        out.legal_at_end = replay.legal_moves();
    }
    return out;
}

// The budget rows of a random or culture study: LO..HI then unlimited (stored as -1).
std::vector<std::int32_t> budget_rows(const study::StudyOptions& o) {
    std::vector<std::int32_t> rows;
    if (!o.unrestricted) {
        for (std::int32_t g = o.budget_lo; g <= o.budget_hi; ++g) {
            rows.push_back(g);
        }
    }
    rows.push_back(dialogue::kUnlimitedBudget);
    return rows;
}
std::int64_t stored_budget(std::int32_t g) {
    return g == dialogue::kUnlimitedBudget ? -1 : g;
}

// Arcs of a precedence graph: (j, k) iff j beats k in both role orders.
using Arcs = std::set<std::pair<std::size_t, std::size_t>>;
Arcs arcs_of(std::size_t n, const std::function<Role(std::size_t, std::size_t)>& winner) {
    Arcs arcs;
    for (std::size_t j = 0; j < n; ++j) {
        for (std::size_t k = 0; k < n; ++k) {
            if (j != k && winner(j, k) == Role::Pro && winner(k, j) == Role::Opp) {
                arcs.insert({j, k});
            }
        }
    }
    return arcs;
}
bool linked(const Arcs& a, std::size_t j, std::size_t k) {
    return a.count({j, k}) != 0 || a.count({k, j}) != 0;
}

struct Expected {
    Table trials, budgets, privacy, audit, matches;
};

void add_trial_row(Expected& e, const study::StudyOptions& o, const TrialSetup& t,
                   std::int64_t trial, bool generated) {
    const std::size_t n = t.agents.size();
    std::int64_t gt_pro = 0;
    for (std::size_t p = 0; p < n; ++p) {
        for (std::size_t q = 0; q < n; ++q) {
            gt_pro += p != q && t.omega[p][q] == Role::Pro;
        }
    }
    const Arcs gt = arcs_of(n, [&](std::size_t p, std::size_t q) { return t.omega[p][q]; });
    const auto count = [](std::size_t v) { return static_cast<std::int64_t>(v); };
    e.trials[{trial}] = {
        {"arguments", count(t.culture->arguments.size())},
        {"nodes", count(t.culture->nodes.size())},
        {"attacks", count(t.culture->attacks.size())},
        {"culture_hash",
         generated ? static_cast<std::int64_t>(model::content_hash(*t.culture)) : 0},
        {"pairs", count(n * (n - 1))},
        {"gt_pro", gt_pro},
        {"gt_arcs", count(gt.size())}};
    (void)o;
}

// The random and culture kinds: every budget row of every strategy, the privacy histogram of
// the unrestricted dialogues and (culture kind) the audit.
void expect_sweep(Expected& e, const study::StudyOptions& o, const TrialSetup& t,
                  std::int64_t trial, bool audit) {
    const std::size_t n = t.agents.size();
    const std::vector<std::int32_t> rows = budget_rows(o);
    const Arcs gt = arcs_of(n, [&](std::size_t p, std::size_t q) { return t.omega[p][q]; });
    for (std::size_t s = 0; s < o.strategies.size(); ++s) {
        const dialogue::Strategy& st = *t.strategies[s];
        const std::uint64_t tag = strategy_name_hash(o.strategies[s]);
        // winners[row][pro][opp]
        std::vector<std::vector<std::vector<Role>>> winners(
            rows.size(), std::vector<std::vector<Role>>(n, std::vector<Role>(n, Role::Opp)));
        for (std::size_t r = 0; r < rows.size(); ++r) {
            const std::int32_t g = rows[r];
            const auto s_idx = static_cast<std::int64_t>(s);
            auto& counts = e.budgets[{trial, s_idx, stored_budget(g)}];
            for (const char* c : {"dialogues", "conceded", "wrong", "pro_wins"}) {
                counts[c] += 0;
            }
            for (std::size_t p = 0; p < n; ++p) {
                for (std::size_t q = 0; q < n; ++q) {
                    if (p == q) {
                        continue;
                    }
                    const Played d =
                        play(t, p, q, g, g, st, st, dialogue_seed(o.seed, trial, p, q, tag));
                    const dialogue::Outcome& out = d.outcome;
                    winners[r][p][q] = out.winner;
                    counts["dialogues"] += 1;
                    counts["conceded"] += out.end == EndKind::Conceded;
                    counts["wrong"] += out.winner != t.omega[p][q];
                    counts["pro_wins"] += out.winner == Role::Pro;
                    if (g == dialogue::kUnlimitedBudget) {
                        const std::int64_t cost = std::max(out.spent[0], out.spent[1]);
                        e.privacy[{trial, s_idx, cost}]["dialogues"] += 1;
                    }
                    if (audit) {
                        const model::Culture& c = *t.culture;
                        auto row = [&](model::NodeId node) -> auto& {
                            return e.audit[{trial, s_idx, stored_budget(g),
                                            static_cast<std::int64_t>(c.nodes[node].argument)}];
                        };
                        if (out.moves.empty()) { // the opening itself was unaffordable
                            row(t.tables->opening().value())["unaffordable"] += 1;
                        } else {
                            row(out.moves.back().node)["decided"] += 1;
                            for (model::NodeId m : d.legal_at_end) {
                                row(m)["unaffordable"] += 1;
                            }
                        }
                    }
                }
            }
            const Arcs re =
                arcs_of(n, [&](std::size_t p, std::size_t q) { return winners[r][p][q]; });
            std::int64_t c1 = 0, c2 = 0, c3 = 0;
            for (std::size_t j = 0; j < n; ++j) {
                for (std::size_t k = j + 1; k < n; ++k) {
                    const bool in_re = linked(re, j, k), in_gt = linked(gt, j, k);
                    if (!in_re && !in_gt) {
                        ++c3;
                    } else if (in_re != in_gt) {
                        ++c2;
                    } else if (re.count({j, k}) != gt.count({j, k})) {
                        ++c1; // both have an arc, in opposite directions
                    }
                }
            }
            counts["c1"] = c1;
            counts["c2"] = c2;
            counts["c3"] = c3;
            counts["re_arcs"] = static_cast<std::int64_t>(re.size());
        }
        // Flips (from the previous row; the unlimited row follows HI) and differences from the
        // unlimited dialogue, per dialogue.
        for (std::size_t r = 0; r < rows.size(); ++r) {
            std::int64_t flips = 0, differs = 0;
            for (std::size_t p = 0; p < n; ++p) {
                for (std::size_t q = 0; q < n; ++q) {
                    if (p != q) {
                        flips += r > 0 && winners[r][p][q] != winners[r - 1][p][q];
                        differs += winners[r][p][q] != winners.back()[p][q];
                    }
                }
            }
            auto& counts = e.budgets[{trial, static_cast<std::int64_t>(s), stored_budget(rows[r])}];
            counts["flips"] = flips;
            counts["differs_unlimited"] = differs;
        }
    }
}

void expect_matches(Expected& e, const study::StudyOptions& o, const TrialSetup& t,
                    std::int64_t trial) {
    const std::size_t n = t.agents.size();
    for (std::size_t sp = 0; sp < o.strategies.size(); ++sp) {
        for (std::size_t so = 0; so < o.strategies.size(); ++so) {
            const std::uint64_t pro_tag = strategy_name_hash(o.strategies[sp]);
            const std::uint64_t opp_tag = strategy_name_hash(o.strategies[so]);
            auto& counts =
                e.matches[{trial, static_cast<std::int64_t>(sp), static_cast<std::int64_t>(so)}];
            for (std::size_t p = 0; p < n; ++p) {
                for (std::size_t q = 0; q < n; ++q) {
                    if (p == q) {
                        continue;
                    }
                    const dialogue::Outcome out =
                        play(
                            t, p, q, o.pro_budget, o.opp_budget, *t.strategies[sp],
                            *t.strategies[so],
                            base::derive_seed(dialogue_seed(o.seed, trial, p, q, pro_tag), opp_tag))
                            .outcome;
                    counts["dialogues"] += 1;
                    counts["pro_wins"] += out.winner == Role::Pro;
                    counts["conceded"] += out.end == EndKind::Conceded;
                    counts["wrong"] += out.winner != t.omega[p][q];
                }
            }
        }
    }
}

// Runs the study into a scratch folder (two threads, so the per-thread sums are exercised too)
// and checks every table the kind stores against the reference.
void check_study(study::StudyOptions o, const model::Culture* fixed,
                 const std::set<std::string>& may_be_zero = {"culture_hash"}) {
    TempDir dir;
    o.out = (dir.path / "s").string();
    o.threads = 2;
    o.quiet = true;
    REQUIRE_FALSE(study::validate(o).has_value());
    REQUIRE(study::run_study(o, fixed) == 0);
    const results::Store store = results::Store::open(o.out);

    Expected e;
    for (std::int64_t trial = 0; trial < o.trials; ++trial) {
        std::optional<model::Culture> generated;
        if (fixed == nullptr) {
            random::RandomCultureOptions ro;
            ro.convention = o.convention;
            ro.arguments = static_cast<std::uint32_t>(o.arguments);
            ro.attack_samples = static_cast<std::uint32_t>(o.attacks);
            generated.emplace(random::random_culture(culture_seed(o.seed, trial), ro));
        }
        const TrialSetup t = set_up(o, fixed != nullptr ? *fixed : *generated, trial);
        add_trial_row(e, o, t, trial, fixed == nullptr);
        if (o.kind == study::Kind::Tournament) {
            expect_matches(e, o, t, trial);
        } else {
            expect_sweep(e, o, t, trial, o.kind == study::Kind::Culture);
        }
    }
    compare("trials", e.trials, read_table(store, "trials"), may_be_zero);
    if (o.kind == study::Kind::Tournament) {
        compare("matches", e.matches, read_table(store, "matches"), may_be_zero);
        return;
    }
    compare("budgets", e.budgets, read_table(store, "budgets"), may_be_zero);
    compare("privacy", e.privacy, read_table(store, "privacy"), may_be_zero);
    if (o.kind == study::Kind::Culture) {
        compare("audit", e.audit, read_table(store, "audit"), may_be_zero);
    }
}

} // namespace

TEST_CASE("oracle: every count of a random study, both conventions") {
    for (random::Convention convention : {random::Convention::Authors, random::Convention::Paper}) {
        study::StudyOptions o;
        o.kind = study::Kind::Random;
        o.convention = convention;
        o.seed = 11;
        o.trials = 2;
        o.agents = 12;
        o.arguments = 14;
        o.attacks = convention == random::Convention::Paper ? 30 : 40;
        o.budgets = "0..12";
        CAPTURE(static_cast<int>(convention));
        check_study(o, nullptr);
    }
}

TEST_CASE("oracle: a random study's unrestricted dialogues only") {
    study::StudyOptions o;
    o.kind = study::Kind::Random;
    o.seed = 5;
    o.trials = 2;
    o.agents = 12;
    o.arguments = 14;
    o.attacks = 40;
    o.unrestricted = true;
    // One row per strategy, the unlimited one: no flips, nothing differs from itself, and at
    // unlimited budget nobody concedes, so neither do the arcs come out reversed here.
    check_study(o, nullptr, {"flips", "differs_unlimited", "conceded", "c1"});
}

TEST_CASE("oracle: every count of a culture study with its audit (boat.culture)") {
    const model::Culture boat = load("boat.culture");
    study::StudyOptions o;
    o.kind = study::Kind::Culture;
    o.culture_file = "boat.culture";
    o.seed = 3;
    o.trials = 2;
    o.agents = 10;
    o.budgets = "4..24";
    check_study(o, &boat);
}

TEST_CASE("oracle: every count of a culture study on the seat culture, all strategies") {
    const model::Culture seat = load("seat.culture");
    study::StudyOptions o;
    o.kind = study::Kind::Culture;
    o.culture_file = "seat.culture";
    o.seed = 9;
    o.trials = 2;
    o.agents = 12;
    o.budgets = "0..8";
    o.strategies = dialogue::strategy_names();
    check_study(o, &seat);
}

TEST_CASE("oracle: every count of a tournament, unequal budgets (boat.culture)") {
    const model::Culture boat = load("boat.culture");
    study::StudyOptions o;
    o.kind = study::Kind::Tournament;
    o.culture_file = "boat.culture";
    o.seed = 4;
    o.trials = 2;
    o.agents = 10;
    o.budget_pro = std::to_string(9); // (a literal trips GCC 12's false -Wrestrict at -O3)
    o.budget_opp = std::to_string(14);
    check_study(o, &boat);
}
