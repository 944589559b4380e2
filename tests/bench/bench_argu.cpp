// Benchmarks of the argumentation engine (not a test; prints medians of repeated runs):
//   1. the experiments' workload: random alteroceptive cultures (50 arguments, 400 attack
//      samples), every ordered pair of random agents, failing facts removed by the active mask,
//      DS-PR of motion.H.pro;
//   2. DS-PR of every argument of the 100-argument conformance frameworks (hot path);
//   3. DS-PR on one generated ICCMA-size framework (20,000 arguments), with its witness.
// Usage: bench_argu [conformance folder] [--quick]
//        bench_argu --export DIR N    the instances of tests/bench/compare_iccma.py

#include "culture/agents/population.h"
#include "culture/argu/acceptance.h"
#include "culture/argu/grounded.h"
#include "culture/argu/read.h"
#include "culture/argu/solve.h"
#include "culture/base/rng.h"
#include "culture/dialogue/framework.h"
#include "culture/dialogue/objective.h"
#include "culture/experiment/experiment.h"
#include "culture/random/random_culture.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fmt/format.h>
#include <stdexcept>
#include <string>
#include <vector>

using namespace culture;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

// CPU seconds of this process: the figure that matters on a shared machine ("per core").
double cpu_now() {
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// The pair's framework as omega sees it: the culture's own verifiers run by the VM, failing
// arguments removed by the rule the dialogue runtime uses (built outside the timed loop).
void mask_for_pair(experiment::Worker& worker, const model::Agent& pro, const model::Agent& opp,
                   base::Bitset& active) {
    active.set_all();
    dialogue::remove_failing(worker.verdicts(pro.values, opp.values), active);
}

// One random culture of the workload and the ground-truth masks of its ordered pairs.
struct Instance {
    model::Culture culture;
    argu::Framework af;
    std::vector<base::Bitset> masks;
};

std::vector<Instance> workload_instances(int cultures, int agent_count) {
    std::vector<Instance> instances;
    for (int k = 0; k < cultures; ++k) {
        Instance inst;
        inst.culture = random::random_culture(static_cast<std::uint64_t>(1000 + k));
        inst.af = dialogue::framework_of(inst.culture);
        const auto population = std::get<std::vector<model::Agent>>(
            agents::draw_population(inst.culture, static_cast<std::size_t>(agent_count), 5000,
                                    static_cast<std::uint64_t>(k)));
        base::Bitset active(inst.af.size());
        const experiment::Context context(inst.culture, std::nullopt, {"defensive"});
        experiment::Worker verdicts(context);
        for (const auto& p : population) {
            for (const auto& o : population) {
                if (&p != &o) {
                    mask_for_pair(verdicts, p, o, active);
                    inst.masks.push_back(active);
                }
            }
        }
        instances.push_back(std::move(inst));
    }
    return instances;
}

void bench_workload(int cultures, int agent_count, int repeats) {
    const std::vector<Instance> instances = workload_instances(cultures, agent_count);
    std::size_t nodes = 0, attacks = 0;
    for (const Instance& inst : instances) {
        nodes += inst.af.size();
        attacks += inst.af.attack_count();
    }
    std::vector<double> rates, cpu_rates;
    std::size_t queries = 0, yes = 0, searched = 0;
    for (int r = 0; r < repeats; ++r) {
        argu::Workspace ws;
        queries = yes = 0;
        const auto start = Clock::now();
        const double cpu = cpu_now();
        for (const Instance& inst : instances) {
            for (const base::Bitset& mask : inst.masks) {
                yes += argu::sceptically_preferred(inst.af, mask, 0, ws) ? 1U : 0U;
                ++queries;
            }
        }
        rates.push_back(static_cast<double>(queries) / seconds_since(start));
        cpu_rates.push_back(static_cast<double>(queries) / (cpu_now() - cpu));
        searched = ws.searches;
    }
    fmt::print("workload: {} random cultures (mean {:.0f} nodes, {:.0f} attacks), {} agents, "
               "{} ordered pairs\n",
               cultures, static_cast<double>(nodes) / cultures,
               static_cast<double>(attacks) / cultures, agent_count, queries);
    fmt::print("  DS-PR motion.H.pro: median {:.0f} queries/s wall, {:.0f} per CPU-second, over "
               "{} runs; proponent wins {:.1f}%; exact search needed in {} of {} ({:.3f}%)\n",
               median(rates), median(cpu_rates), repeats,
               100.0 * static_cast<double>(yes) / static_cast<double>(queries), searched, queries,
               100.0 * static_cast<double>(searched) / static_cast<double>(queries));
}

void bench_conformance(const std::filesystem::path& dir, int repeats) {
    std::vector<argu::Framework> afs;
    if (!std::filesystem::is_directory(dir)) {
        fmt::print("conformance ds-pr: {} not found, skipped\n", dir.string());
        return;
    }
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() == ".apx") {
            auto r = argu::read_framework(e.path(), argu::Format::Apx);
            if (!r.error) {
                afs.push_back(std::move(r.framework));
            }
        }
    }
    if (afs.empty()) {
        return;
    }
    std::vector<double> rates, cpu_rates;
    std::size_t queries = 0;
    std::uint64_t searched = 0;
    for (int r = 0; r < repeats; ++r) {
        argu::Workspace ws;
        queries = 0;
        const auto start = Clock::now();
        const double cpu = cpu_now();
        for (const auto& af : afs) {
            for (argu::NodeId q = 0; q < af.size(); ++q) {
                argu::sceptically_preferred(af, q, ws);
                ++queries;
            }
        }
        rates.push_back(static_cast<double>(queries) / seconds_since(start));
        cpu_rates.push_back(static_cast<double>(queries) / (cpu_now() - cpu));
        searched = ws.searches;
    }
    fmt::print("conformance ds-pr, one query at a time (hot path): {} frameworks, {} queries: "
               "median {:.0f} queries/s wall, {:.0f} per CPU-second, over {} runs (exact search in "
               "{})\n",
               afs.size(), queries, median(rates), median(cpu_rates), repeats, searched);
    // Every argument of each framework through one FrameworkQueries (built inside the timing):
    // the in-process figure compared with other solvers' in-process rates.
    rates.clear();
    cpu_rates.clear();
    std::size_t kept = 0;
    for (int r = 0; r < repeats; ++r) {
        queries = kept = 0;
        const auto start = Clock::now();
        const double cpu = cpu_now();
        for (const auto& af : afs) {
            argu::FrameworkQueries many(af);
            for (argu::NodeId q = 0; q < af.size(); ++q) {
                many.sceptically_preferred(q);
                ++queries;
            }
            kept += many.known_preferred();
        }
        rates.push_back(static_cast<double>(queries) / seconds_since(start));
        cpu_rates.push_back(static_cast<double>(queries) / (cpu_now() - cpu));
    }
    fmt::print("conformance ds-pr, one FrameworkQueries per framework: {} queries: median {:.0f} "
               "queries/s wall, {:.0f} per CPU-second, over {} runs ({} preferred extensions "
               "kept)\n",
               queries, median(rates), median(cpu_rates), repeats, kept);
}

// A generated framework of ICCMA size: `attacks` attacks between uniformly random arguments
// (Erdős–Rényi style, sparse), which leaves many cycles for the exact search.
argu::Framework iccma_size(std::uint32_t n, std::size_t attack_count, std::uint64_t seed) {
    base::Rng rng(seed);
    std::vector<argu::Attack> attacks;
    for (std::size_t k = 0; k < attack_count; ++k) {
        attacks.push_back(
            {static_cast<argu::NodeId>(rng.below(n)), static_cast<argu::NodeId>(rng.below(n))});
    }
    return argu::Framework(n, attacks);
}

// The query on it: the last argument grounded leaves undecided, so that the exact search works.
argu::NodeId iccma_query(const argu::Framework& af) {
    argu::Workspace probe;
    argu::grounded_labelling(af, probe);
    argu::NodeId query = 0;
    for (argu::NodeId x = 0; x < af.size(); ++x) {
        if (!probe.in.test(x) && !probe.out.test(x)) {
            query = x;
        }
    }
    return query;
}

void bench_iccma(int repeats) {
    const argu::Framework af = iccma_size(20000, 50000, 11);
    const argu::NodeId query = iccma_query(af);
    argu::Workspace probe;
    argu::grounded_labelling(af, probe);
    std::size_t undecided = 0;
    for (argu::NodeId x = 0; x < af.size(); ++x) {
        undecided += !probe.in.test(x) && !probe.out.test(x) ? 1U : 0U;
    }
    std::vector<double> times, witness_times;
    bool accepted = false;
    std::uint64_t searched = 0;
    for (int r = 0; r < repeats; ++r) {
        argu::Workspace ws;
        auto start = Clock::now();
        accepted = argu::sceptically_preferred(af, query, ws);
        times.push_back(seconds_since(start));
        searched = ws.searches;
        start = Clock::now();
        argu::decide(af, argu::Task{argu::Mode::Sceptical, argu::Semantics::Preferred}, query);
        witness_times.push_back(seconds_since(start));
    }
    fmt::print(
        "ICCMA-size (random, 2.5 attacks per argument): {} arguments, {} attacks, {} undecided by "
        "grounded: DS-PR of argument {} = {} ({}): median {:.3f} ms, with witness {:.3f} "
        "ms\n",
        af.size(), af.attack_count(), undecided, query + 1, accepted ? "YES" : "NO",
        searched ? "exact search" : "grounded", 1e3 * median(times), 1e3 * median(witness_times));
}

// Writes `af` restricted to `active` as ICCMA i23 (active nodes renumbered 1..m in id order);
// returns the i23 id of `query` (which must be active).
std::uint32_t write_i23(const std::filesystem::path& file, const argu::Framework& af,
                        const base::Bitset& active, argu::NodeId query) {
    std::vector<std::uint32_t> id(af.size(), 0);
    std::uint32_t m = 0;
    for (argu::NodeId x = 0; x < af.size(); ++x) {
        if (active.test(x)) {
            id[x] = ++m;
        }
    }
    std::string text = fmt::format("p af {}\n", m);
    for (argu::NodeId x = 0; x < af.size(); ++x) {
        for (argu::NodeId t : af.targets(x)) {
            if (active.test(x) && active.test(t)) {
                text += fmt::format("{} {}\n", id[x], id[t]);
            }
        }
    }
    std::FILE* out = std::fopen(file.c_str(), "wb");
    const bool ok = out != nullptr && std::fwrite(text.data(), 1, text.size(), out) == text.size();
    if (out == nullptr || std::fclose(out) != 0 || !ok) {
        throw std::runtime_error("cannot write " + file.string());
    }
    return id[query];
}

// The per-process comparison's instances (tests/bench/compare_iccma.py): `count` ground-truth
// frameworks of the workload (pairs spread evenly over its cultures) with DS-PR of motion.H.pro,
// and the ICCMA-size framework with its query, each answered in process. Writes DIR/*.i23 and
// DIR/queries.tsv (file, argument, YES|NO).
void export_instances(const std::filesystem::path& dir, std::size_t count) {
    std::filesystem::create_directories(dir);
    std::string tsv;
    argu::Workspace ws;
    const std::vector<Instance> instances = workload_instances(20, 50);
    std::size_t total = 0;
    for (const Instance& inst : instances) {
        total += inst.masks.size();
    }
    const std::size_t step = std::max<std::size_t>(1, total / std::max<std::size_t>(1, count));
    std::size_t k = 0, written = 0;
    for (std::size_t c = 0; c < instances.size(); ++c) {
        for (std::size_t p = 0; p < instances[c].masks.size(); ++p, ++k) {
            if (k % step != 0 || written == count) {
                continue;
            }
            const base::Bitset& mask = instances[c].masks[p];
            const std::string name = fmt::format("gt-{:02}-{:04}.i23", c, p);
            const std::uint32_t q = write_i23(dir / name, instances[c].af, mask, 0);
            const bool yes = argu::sceptically_preferred(instances[c].af, mask, 0, ws);
            tsv += fmt::format("{}\t{}\t{}\n", name, q, yes ? "YES" : "NO");
            ++written;
        }
    }
    const argu::Framework big = iccma_size(20000, 50000, 11);
    const argu::NodeId query = iccma_query(big);
    const base::Bitset all(big.size(), true);
    const std::uint32_t q = write_i23(dir / "iccma-size.i23", big, all, query);
    tsv += fmt::format("iccma-size.i23\t{}\t{}\n", q,
                       argu::sceptically_preferred(big, query, ws) ? "YES" : "NO");
    std::FILE* out = std::fopen((dir / "queries.tsv").c_str(), "wb");
    if (out == nullptr || std::fwrite(tsv.data(), 1, tsv.size(), out) != tsv.size() ||
        std::fclose(out) != 0) {
        throw std::runtime_error("cannot write " + (dir / "queries.tsv").string());
    }
    fmt::print("wrote {} ground-truth frameworks and iccma-size.i23 to {}\n", written,
               dir.string());
}

} // namespace

int main(int argc, char** argv) {
    std::filesystem::path conformance = "tests/conformance/data";
    bool quick = false;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--quick") {
            quick = true;
        } else if (arg == "--export" && i + 2 < argc) {
            export_instances(argv[i + 1], std::stoul(argv[i + 2]));
            return 0;
        } else if (arg.starts_with("-")) {
            fmt::print(stderr, "usage: bench_argu [CONFORMANCE_DIR] [--quick] | --export DIR N\n");
            return 2;
        } else {
            conformance = arg;
        }
    }
    bench_workload(quick ? 2 : 20, quick ? 20 : 50, quick ? 1 : 5);
    std::fflush(stdout);
    bench_iccma(quick ? 1 : 5);
    std::fflush(stdout);
    bench_conformance(conformance / "ds-pr", quick ? 1 : 3);
}
