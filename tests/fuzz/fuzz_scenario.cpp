// libFuzzer target for scenario files (sim/src/scenario_file.cpp, TOML through toml++): a text
// gives a ScenarioSpec or a ScenarioError at a line and column, never a crash, another exception,
// a hang or unbounded memory. What it accepts must keep the reader's promises (scenario_file.h,
// sim/README.md "Scenario files"): at most kMaxVessels vessels, every drawn start and goal in the
// water and outside every obstacle; its water must come back exactly from the text a study's
// store keeps of it; and the world must take a few steps of it with every position finite.

#include "culture/base/seeds.h"
#include "culture/sim/obstacle.h"
#include "culture/sim/run.h"
#include "culture/sim/scenario_file.h"

#include <cmath>
#include <cstdint>
#include <string>

using namespace culture;

namespace {

bool in_water(const sim::Water& w, const Eigen::Vector2d& p) {
    return p.x() >= w.min.x() && p.x() <= w.max.x() && p.y() >= w.min.y() && p.y() <= w.max.y();
}

void check_draw(const sim::ScenarioSpec& spec, const sim::Scenario& s) {
    std::size_t placed = 0;
    for (const sim::Fleet& f : spec.fleets) {
        placed += f.count;
    }
    if (s.boats.size() > sim::kMaxVessels || s.boats.size() < placed) {
        __builtin_trap(); // every fleet's vessels, and no more than the limit
    }
    for (const sim::BoatPlan& b : s.boats) {
        for (const Eigen::Vector2d& p : {b.start, b.goal}) {
            if (!in_water(s.water, p) || sim::obstacle_at(s.water, p) >= 0) {
                __builtin_trap(); // a vessel placed where the reader promised none is
            }
        }
        if (b.fleet >= s.fleet_names.size() || !std::isfinite(b.depart) || !(b.speed > 0.0)) {
            __builtin_trap();
        }
    }
}

// A few steps of the Nominal run: the physics on whatever geometry the reader accepts.
void check_steps(const sim::Scenario& s) {
    sim::SimParams params;
    params.run.max_steps = 40;
    static sim::World world; // reused, as a study's workspace is
    static sim::RunRecord record;
    const sim::Verdicts verdicts(sim::pair_count(static_cast<std::uint32_t>(s.boats.size())));
    sim::run_world(s, verdicts, sim::RunKind::Nominal, params, world, record);
    for (const sim::BoatTrack& t : record.boats) {
        for (const sim::PathSample& p : t.path) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.heading)) {
                __builtin_trap();
            }
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    sim::ScenarioSpec spec;
    try {
        spec = sim::parse_scenario(text, "fuzz.toml");
    } catch (const sim::ScenarioError& e) {
        if (e.line == 0 || e.column == 0 || e.what_.empty()) {
            __builtin_trap(); // every refusal names its place and what is wrong
        }
        return 0;
    }
    (void)sim::scenario_hash(spec);
    // The water as a study's store keeps it (the fact scenario_water) comes back exactly.
    const sim::Water back = sim::water_from_text(sim::water_text(spec.water));
    if (back.min != spec.water.min || back.max != spec.water.max ||
        back.obstacles.size() != spec.water.obstacles.size()) {
        __builtin_trap();
    }
    for (std::size_t k = 0; k < back.obstacles.size(); ++k) {
        if (back.obstacles[k].name != spec.water.obstacles[k].name ||
            back.obstacles[k].points != spec.water.obstacles[k].points) {
            __builtin_trap();
        }
    }
    for (std::uint64_t trial : {std::uint64_t{0}, std::uint64_t{1}}) {
        const sim::Scenario s = sim::draw_scenario(spec, base::trial_seed(7, trial));
        check_draw(spec, s);
        if (trial == 0 && !s.boats.empty()) {
            check_steps(s);
        }
    }
    return 0;
}
