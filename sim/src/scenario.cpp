#include "culture/sim/scenario.h"

#include "culture/base/rng.h"
#include "culture/base/seeds.h"
#include "value_hash.h"

#include <cmath>

namespace culture::sim {

Eigen::Vector2d arrival_point(const Water& w, Edge edge, double inset, double u) {
    const double x = w.min.x() + inset + u * (w.length() - 2.0 * inset);
    const double y = w.min.y() + inset + u * (w.width() - 2.0 * inset);
    switch (edge) {
    case Edge::West:
        return {w.min.x() + inset, y};
    case Edge::East:
        return {w.max.x() - inset, y};
    case Edge::South:
        return {x, w.min.y() + inset};
    case Edge::North:
        return {x, w.max.y() - inset};
    }
    return {x, y};
}

namespace {

Edge opposite(Edge e) {
    switch (e) {
    case Edge::West:
        return Edge::East;
    case Edge::East:
        return Edge::West;
    case Edge::South:
        return Edge::North;
    case Edge::North:
        return Edge::South;
    }
    return e;
}

} // namespace

std::string_view road_rules_name(RoadRules rules) {
    return rules == RoadRules::Paper ? "paper" : "colregs";
}

std::string_view edge_name(Edge edge) {
    static constexpr std::string_view names[] = {"west", "east", "south", "north"};
    return names[static_cast<std::size_t>(edge)];
}

std::uint64_t scenario_hash(const ScenarioSpec& s) {
    ValueHasher h(0x7363656e); // "scen"
    h << std::uint64_t{static_cast<std::uint8_t>(s.rules)} << s.water.min << s.water.max
      << s.water.obstacle_range << std::uint64_t{s.water.obstacles.size()};
    for (const Polygon& p : s.water.obstacles) {
        h << std::uint64_t{p.points.size()};
        for (const Eigen::Vector2d& v : p.points) {
            h << v;
        }
    }
    h << std::uint64_t{s.fleets.size()};
    for (const Fleet& f : s.fleets) {
        h << std::uint64_t{f.count} << f.start << f.step << f.start_spread << f.goal << f.goal_step
          << f.goal_spread << f.speed << f.depart << f.depart_step;
    }
    const Arrivals& a = s.arrivals;
    h << a.rate << a.until << std::uint64_t{a.max} << std::uint64_t{a.edges.size()};
    for (Edge e : a.edges) {
        h << std::uint64_t{static_cast<std::uint8_t>(e)};
    }
    h << a.inset << a.speed_min << a.speed_max;
    return h.h;
}

Scenario draw_scenario(const ScenarioSpec& spec, std::uint64_t trial_seed) {
    Scenario s;
    s.rules = spec.rules;
    s.water = spec.water;
    base::Rng rng(base::stream_seed(trial_seed, base::TrialStream::Scenario));
    auto spread = [&] { return 2.0 * rng.unit() - 1.0; };
    for (std::uint32_t f = 0; f < spec.fleets.size(); ++f) {
        const Fleet& fleet = spec.fleets[f];
        s.fleet_names.push_back(fleet.name);
        for (std::uint32_t k = 0; k < fleet.count; ++k) {
            const double kd = k;
            BoatPlan b;
            b.fleet = f;
            b.speed = fleet.speed;
            b.depart = fleet.depart + kd * fleet.depart_step;
            const double u_start = spread(); // the start's draw first, then the goal's
            b.start = fleet.start + fleet.step * kd + fleet.start_spread * u_start;
            const double u_goal = spread();
            b.goal = fleet.goal + fleet.goal_step * kd + fleet.goal_spread * u_goal;
            s.boats.push_back(b);
        }
    }
    const Arrivals& a = spec.arrivals;
    if (a.rate > 0.0 && a.max > 0 && !a.edges.empty()) {
        s.fleet_names.push_back(a.name);
        base::Rng spawn(base::stream_seed(trial_seed, base::TrialStream::Spawn));
        double t = 0.0;
        for (std::uint32_t k = 0; k < a.max; ++k) {
            t += -std::log1p(-spawn.unit()) / a.rate; // exponential inter-arrival times
            if (t >= a.until) {
                break;
            }
            const Edge from = a.edges[spawn.below(a.edges.size())];
            Edge to = opposite(from);
            if (a.edges.size() > 1) { // another of the edges, uniformly
                auto pick = static_cast<std::size_t>(spawn.below(a.edges.size() - 1));
                std::size_t from_index = 0;
                while (a.edges[from_index] != from) {
                    ++from_index;
                }
                pick += pick >= from_index ? 1 : 0;
                to = a.edges[pick];
            }
            BoatPlan b;
            b.fleet = static_cast<std::uint32_t>(spec.fleets.size());
            b.depart = t;
            b.start = arrival_point(spec.water, from, a.inset, spawn.unit());
            b.goal = arrival_point(spec.water, to, a.inset, spawn.unit());
            b.speed = a.speed_min + spawn.unit() * (a.speed_max - a.speed_min);
            s.boats.push_back(b);
        }
    }
    return s;
}

} // namespace culture::sim
