// Conformance of the argumentation engine against the data set in tests/conformance/data:
//   ds-pr/  59 frameworks of 100 arguments with µ-toksia's DS-PR answers (answers.tsv);
//   small/  32 frameworks of 10 arguments, every task checked against brute force.
// Every query goes through both the hot path (acceptance.h) and the witness path (solve.h);
// the witnesses are verified too. Prints the agreement; exits 1 unless it is 100%, and also when
// a part of the data set is missing or empty (a fresh clone must run every check).
// Usage: conformance_argu <conformance folder>

#include "../unit/argu/brute_force.h"
#include "culture/argu/acceptance.h"
#include "culture/argu/check.h"
#include "culture/argu/read.h"
#include "culture/argu/solve.h"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>

using namespace culture::argu;
namespace fs = std::filesystem;

namespace {

struct Tally {
    std::size_t queries = 0, agree = 0;
    void record(bool ok, const std::string& what) {
        ++queries;
        if (ok) {
            ++agree;
        } else if (queries - agree <= 20) {
            fmt::print(stderr, "MISMATCH {}\n", what);
        }
    }
};

std::map<std::string, ReadResult> cache;

const ReadResult& load(const fs::path& path) {
    auto it = cache.find(path.string());
    if (it == cache.end()) {
        it = cache.emplace(path.string(), read_framework(path, Format::Apx)).first;
        if (it->second.error) {
            fmt::print(stderr, "{}\n", it->second.error->to_string());
            std::exit(3);
        }
    }
    return it->second;
}

void run_ds_pr(const fs::path& dir, Tally& tally) {
    std::ifstream answers(dir / "answers.tsv");
    std::string line;
    Workspace ws;
    std::map<std::string, FrameworkQueries> queries; // one per instance, across its answers
    while (std::getline(answers, line)) {
        std::istringstream fields(line);
        std::string instance, argument, expected;
        if (!(fields >> instance >> argument >> expected)) {
            continue;
        }
        const ReadResult& read = load(dir / instance);
        const auto query = find_argument(read, argument);
        const bool yes = expected == "YES";
        const std::string what =
            fmt::format("ds-pr {} {} expected {}", instance, argument, expected);
        if (!query) {
            tally.record(false, what + " (argument not found)");
            continue;
        }
        const bool hot = sceptically_preferred(read.framework, *query, ws);
        auto many = queries.try_emplace(instance, read.framework).first;
        const bool kept = many->second.sceptically_preferred(*query);
        const Decision d =
            decide(read.framework, Task{Mode::Sceptical, Semantics::Preferred}, *query);
        bool ok = hot == yes && kept == yes && d.accepted == yes;
        if (!yes) {
            ok = ok && d.witness &&
                 is_preferred(read.framework, to_bitset(read.framework, *d.witness)) &&
                 !to_bitset(read.framework, *d.witness).test(*query);
        }
        tally.record(ok, what);
    }
}

void run_small(const fs::path& dir, Tally& tally) {
    using culture::argu::testing::BruteForce;
    Workspace ws;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".apx") {
            continue;
        }
        const ReadResult& read = load(entry.path());
        const Framework& af = read.framework;
        const BruteForce bf(af);
        const std::vector<culture::argu::testing::Set> ideal{bf.ideal};
        const std::pair<Semantics, const std::vector<culture::argu::testing::Set>*> sems[] = {
            {Semantics::Admissible, &bf.admissible},
            {Semantics::Complete, &bf.complete},
            {Semantics::Preferred, &bf.preferred},
            {Semantics::Stable, &bf.stable},
            {Semantics::SemiStable, &bf.semi_stable},
            {Semantics::Stage, &bf.stage},
            {Semantics::Ideal, &ideal}};
        for (NodeId q = 0; q < af.size(); ++q) {
            for (const auto& [sem, exts] : sems) {
                for (Mode mode : {Mode::Credulous, Mode::Sceptical}) {
                    const bool expected = mode == Mode::Credulous ? BruteForce::in_some(*exts, q)
                                                                  : BruteForce::in_all(*exts, q);
                    const Decision d = decide(af, Task{mode, sem}, q);
                    bool ok = d.accepted == expected;
                    if (d.witness) {
                        const Bitset w = to_bitset(af, *d.witness);
                        ok = ok && is_extension(af, sem, w) &&
                             w.test(q) == (mode == Mode::Credulous);
                    }
                    tally.record(ok, fmt::format("small {} {} {}", entry.path().filename().string(),
                                                 read.names[q], task_name(Task{mode, sem})));
                }
            }
            tally.record(sceptically_preferred(af, q, ws) == BruteForce::in_all(bf.preferred, q),
                         "small hot DS-PR " + read.names[q]);
        }
    }
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        fmt::print(stderr, "usage: conformance_argu <conformance folder>\n");
        return 2;
    }
    const fs::path root = argv[1];
    Tally ds_pr, small;
    for (const fs::path& needed : {root / "ds-pr" / "answers.tsv", root / "small"}) {
        if (!fs::exists(needed)) {
            fmt::print(stderr, "conformance: {} is missing\n", needed.string());
            return 1;
        }
    }
    run_ds_pr(root / "ds-pr", ds_pr);
    run_small(root / "small", small);
    fmt::print("ds-pr (µ-toksia answers): {}/{} agree\n", ds_pr.agree, ds_pr.queries);
    fmt::print("small (brute force, DC/DS x AD/CO/PR/ST/SST/STG/ID): {}/{} agree\n", small.agree,
               small.queries);
    const bool all = ds_pr.agree == ds_pr.queries && small.agree == small.queries &&
                     ds_pr.queries > 0 && small.queries > 0;
    fmt::print("{}\n", all ? "conformance: 100%" : "conformance: FAILED");
    return all ? 0 : 1;
}
