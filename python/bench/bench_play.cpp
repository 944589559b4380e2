// The C++ side of the Python overhead benchmark (python/bench/bench_play.py runs both): the work
// one Culture.play() call does in C++ (the pair's verifier bits, omega, the fast dialogue), in a
// loop over drawn pairs, timed per call.
//
//   bench_python_play FILE [--calls N] [--repeats R] [--strategy S] [--budget G]
//
// FILE `random:SEED` is the paper's random culture of that seed (bench_dialogue's is random:1).
//
// Prints the median CPU nanoseconds per call over R repeats of N calls. The same loop is what
// Culture.play_many runs per pair, so it is the baseline of both Python figures.

#include "culture/agents/population.h"
#include "culture/compiler/compile.h"
#include "culture/experiment/experiment.h"
#include "culture/random/random_culture.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

using namespace culture;

namespace {

constexpr std::size_t kAgents = 64; // the pairs cycle over 64 drawn agents (bench_play.py too)

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_python_play FILE [--calls N] [--repeats R] "
                             "[--strategy S] [--budget G]\n");
        return 2;
    }
    long calls = 100000, repeats = 5;
    std::int32_t budget = 10;
    std::string strategy = "defensive";
    for (int i = 2; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--calls") == 0) {
            calls = std::atol(argv[i + 1]);
        } else if (std::strcmp(argv[i], "--repeats") == 0) {
            repeats = std::atol(argv[i + 1]);
        } else if (std::strcmp(argv[i], "--strategy") == 0) {
            strategy = argv[i + 1];
        } else if (std::strcmp(argv[i], "--budget") == 0) {
            budget = static_cast<std::int32_t>(std::atol(argv[i + 1]));
        }
    }
    model::Culture culture;
    if (std::strncmp(argv[1], "random:", 7) == 0) {
        culture = random::random_culture(std::strtoull(argv[1] + 7, nullptr, 10));
    } else {
        compiler::CompileOutput out = compiler::compile_file(argv[1]);
        if (!out.culture) {
            std::fprintf(stderr, "%s", out.render().c_str());
            return 1;
        }
        culture = std::move(*out.culture);
    }
    const auto agents =
        std::get<std::vector<model::Agent>>(agents::draw_population(culture, kAgents, 1, 0));
    const experiment::Context ctx(culture);
    experiment::Worker worker(ctx);
    const dialogue::Strategy& s = ctx.strategy(strategy);
    std::vector<double> per_call;
    std::uint64_t checksum = 0;
    for (long r = 0; r < repeats; ++r) {
        const std::clock_t start = std::clock(); // CPU time: the machine is shared
        for (long i = 0; i < calls; ++i) {
            const model::Agent& pro = agents[static_cast<std::size_t>(i) % kAgents];
            const model::Agent& opp = agents[static_cast<std::size_t>(i + 1) % kAgents];
            const auto bits = worker.verdicts(pro.values, opp.values);
            const dialogue::Role omega = worker.omega(bits);
            const dialogue::FastResult result =
                worker.play(bits, {budget, budget}, s, s, 1, {pro.values, opp.values});
            checksum += result.moves + (omega == dialogue::Role::Pro ? 1u : 0u);
        }
        per_call.push_back(double(std::clock() - start) * 1e9 / CLOCKS_PER_SEC / double(calls));
    }
    std::printf("C++ play: %.0f ns per call (median of %ld x %ld calls; checksum %llu)\n",
                median(per_call), repeats, calls, static_cast<unsigned long long>(checksum));
    return 0;
}
