#include "culture/sim/scenario.h"

#include "culture/base/rng.h"
#include "culture/base/seeds.h"
#include "value_hash.h"

#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <optional>
#include <stdexcept>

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

std::string water_text(const Water& w) {
    std::string out =
        fmt::format("water {} {} {} {}\n", w.min.x(), w.min.y(), w.max.x(), w.max.y());
    for (const Polygon& o : w.obstacles) {
        out += fmt::format("obstacle\t{}\t", o.name);
        for (std::size_t k = 0; k < o.points.size(); ++k) {
            out += fmt::format("{}{} {}", k == 0 ? "" : " ", o.points[k].x(), o.points[k].y());
        }
        out += "\n";
    }
    return out;
}

namespace {

// The numbers of `text`, separated by single spaces: all of them finite, or nothing.
std::optional<std::vector<double>> numbers(std::string_view text) {
    std::vector<double> out;
    while (!text.empty()) {
        double v = 0.0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec != std::errc{} || !std::isfinite(v)) {
            return std::nullopt;
        }
        out.push_back(v);
        text.remove_prefix(static_cast<std::size_t>(end - text.data()));
        if (!text.empty()) {
            if (text[0] != ' ' || text.size() == 1) {
                return std::nullopt;
            }
            text.remove_prefix(1);
        }
    }
    return out;
}

} // namespace

Water water_from_text(std::string_view text) {
    auto bad = [](const std::string& what) { return std::invalid_argument("the water: " + what); };
    Water w;
    bool seen_water = false;
    std::size_t line_no = 0;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        if (end == std::string_view::npos) {
            throw bad("the last line has no end");
        }
        const std::string_view line = text.substr(0, end);
        text.remove_prefix(end + 1);
        ++line_no;
        if (line_no == 1) {
            const auto v = line.starts_with("water ") ? numbers(line.substr(6)) : std::nullopt;
            if (!v || v->size() != 4 || !((*v)[0] < (*v)[2]) || !((*v)[1] < (*v)[3])) {
                throw bad("line 1 is not `water X0 Y0 X1 Y1`");
            }
            w.min = {(*v)[0], (*v)[1]};
            w.max = {(*v)[2], (*v)[3]};
            seen_water = true;
            continue;
        }
        const std::size_t tab = line.find('\t', 9);
        const auto v = line.starts_with("obstacle\t") && tab != std::string_view::npos
                           ? numbers(line.substr(tab + 1))
                           : std::nullopt;
        if (!v || v->size() < 6 || v->size() % 2 != 0) {
            throw bad(fmt::format("line {} is not `obstacle\tNAME\tX Y X Y X Y ...`", line_no));
        }
        Polygon p;
        p.name = std::string(line.substr(9, tab - 9));
        for (std::size_t k = 0; k < v->size(); k += 2) {
            p.points.emplace_back((*v)[k], (*v)[k + 1]);
        }
        w.obstacles.push_back(std::move(p));
    }
    if (!seen_water) {
        throw bad("it is empty");
    }
    return w;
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
            BoatPlan b;
            b.fleet = f;
            b.speed = fleet.speed;
            b.depart = fleet.depart_of(k);
            const double u_start = spread(); // the start's draw first, then the goal's
            b.start = fleet.start_of(k) + fleet.start_spread * u_start;
            const double u_goal = spread();
            b.goal = fleet.goal_of(k) + fleet.goal_spread * u_goal;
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
