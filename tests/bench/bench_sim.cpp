// bench_sim: one 16-boat trial of the boat simulator with its three runs, timed by phase
// (dialogues of all pairs, physics of the three runs, metrics with Frechet distances), on one
// core, in CPU time; medians over trials. Usage: bench_sim [CULTURE] [--trials N]
#include "culture/base/seeds.h"
#include "culture/compiler/compile.h"
#include "culture/sim/negotiate.h"
#include "culture/sim/scenario.h"
#include "culture/sim/scenario_file.h"
#include "culture/sim/trial.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fmt/format.h>
#include <memory>
#include <string>
#include <vector>

using namespace culture;
namespace {

// CPU time of this (single-threaded) process: stays meaningful on a loaded machine.
double cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    std::string file = "examples/boat.culture";
    int trials = 20;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--trials" && i + 1 < argc) {
            trials = std::stoi(argv[++i]);
        } else {
            file = arg;
        }
    }
    compiler::CompileOutput out = compiler::compile_file(file);
    if (!out.culture) {
        std::fprintf(stderr, "bench_sim: cannot compile %s\n", file.c_str());
        return 1;
    }
    const sim::SimParams params;
    const sim::Negotiator negotiator(*out.culture, "defensive", 30);
    sim::Negotiator::Worker worker(negotiator.context());
    auto ws = std::make_unique<sim::TrialWorkspace>();
    const sim::ScenarioSpec parade = sim::load_scenario(sim::resolve_scenario("parade"));
    std::vector<double> dialogue_ms, physics_ms, frechet_ms, total_ms, steps;
    for (int t = 0; t < trials; ++t) {
        const auto trial = static_cast<std::uint64_t>(t);
        const double start = cpu_ms();
        const sim::Scenario scenario = sim::draw_scenario(parade, base::trial_seed(1, trial));
        const auto boats = negotiator.draw_boats(base::trial_seed(1, trial), 16);
        const sim::Verdicts verdicts =
            negotiator.negotiate(boats, base::trial_seed(1, trial), worker);
        const double dialogues = cpu_ms() - start;
        const double physics_before = ws->physics_seconds, frechet_before = ws->frechet_seconds;
        const sim::TrialResult r = sim::evaluate_trial(scenario, verdicts, params, *ws);
        total_ms.push_back(cpu_ms() - start);
        dialogue_ms.push_back(dialogues);
        physics_ms.push_back(1e3 * (ws->physics_seconds - physics_before));
        frechet_ms.push_back(1e3 * (ws->frechet_seconds - frechet_before));
        steps.push_back(r.runs[0].steps + r.runs[1].steps + r.runs[2].steps);
    }
    fmt::print("{} trials of 16 boats, three runs each (median {:.0f} steps in all, {:.0f} "
               "boat-steps), one core, CPU time, medians:\n",
               trials, median(steps), 16 * median(steps));
    fmt::print("  dialogues (120 pairs, omega included) {:.2f} ms\n", median(dialogue_ms));
    fmt::print("  physics (3 runs)                      {:.1f} ms ({:.0f} ns per boat-step)\n",
               median(physics_ms), 1e6 * median(physics_ms) / (16 * median(steps)));
    fmt::print("  metrics and Frechet (48 distances)    {:.2f} ms\n", median(frechet_ms));
    fmt::print("  whole trial                           {:.1f} ms\n", median(total_ms));
    return 0;
}
