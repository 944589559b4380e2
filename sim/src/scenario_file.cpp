// Scenario files: TOML read by toml++ (Debian's libtomlplusplus-dev), every value checked at its
// place. The reader accepts exactly the keys of sim/README.md "Scenario files": an unknown key is
// refused (a misspelt `spred` would otherwise be silently the default).

#include "culture/sim/scenario_file.h"

#include "culture/base/resources.h"
#include "culture/base/suggest.h"
#include "culture/base/text.h"
#include "culture/io/file.h"
#include "culture/sim/obstacle.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
// Header-only: the culture binary links statically, and Debian ships toml++ as a shared library.
#define TOML_HEADER_ONLY 1
// Arrays and inline tables nest at most this deep (the format needs 2: `points`); toml++'s own
// bound is 256, and its parser and destructors recurse per level.
#define TOML_MAX_NESTED_VALUES 8
#include <toml++/toml.h>

namespace culture::sim {

ScenarioError::ScenarioError(std::string file_, std::uint32_t line_, std::uint32_t column_,
                             std::string what)
    : base::InputError(fmt::format("{}:{}:{}: error: {}", file_, line_, column_, what)),
      file(std::move(file_)), line(line_), column(column_), what_(std::move(what)) {}

namespace {

// The largest coordinate: 1,000 km from the origin, where a path's float samples (run.h) still
// resolve an eighth of a metre, and farther than a boat at 100 m/s sails in the longest run.
constexpr double kMaxCoordinate = 1e6;
// The longest name, title or description.
constexpr std::size_t kMaxTextBytes = 1000;
// The most parts of a dotted key or table name (the format needs 2: `water.obstacle`): toml++
// recurses per part, so `a.a.a...` 100,000 parts deep overflowed the stack.
constexpr int kMaxKeyParts = 8;
// The most obstacle points in a scenario: every boat under way measures its distance to every
// edge at every step (obstacle.h), so they multiply the run's time.
constexpr std::size_t kMaxObstaclePoints = 2000;

// The fastest a vessel goes (sim/README.md, Model and constants): full thrust against the water's
// resistance, linear_drag v + water_drag v^2 = engine_force, 32.7 m/s. A `speed` above it would be
// silently this; rounded up to the 0.1 m/s, as the message and sim/README.md say it.
double hull_speed() {
    const BoatParams b;
    const double v = (-b.linear_drag + std::sqrt(b.linear_drag * b.linear_drag +
                                                 4.0 * b.water_drag * b.engine_force)) /
                     (2.0 * b.water_drag);
    return std::ceil(v * 10.0) / 10.0;
}

class Reader {
  public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const toml::source_region& at, const std::string& what) const {
        throw ScenarioError(file_, at.begin.line, at.begin.column, what);
    }

    // Refuses keys of `table` not in `known`.
    void only(const toml::table& table, std::initializer_list<std::string_view> known,
              std::string_view where) const {
        for (auto&& [key, node] : table) {
            if (std::find(known.begin(), known.end(), key.str()) == known.end()) {
                std::string list;
                for (std::string_view k : known) {
                    list += (list.empty() ? "" : ", ") + std::string(k);
                }
                fail(key.source(),
                     fmt::format("unknown key `{}` in {} (known: {})", key.str(), where, list));
            }
        }
    }

    const toml::node* required(const toml::table& table, std::string_view key,
                               std::string_view where) const {
        const toml::node* node = table.get(key);
        if (node == nullptr) {
            fail(table.source(), fmt::format("{} needs `{}`", where, key));
        }
        return node;
    }

    double number(const toml::node& node, std::string_view key, double min, double max) const {
        std::optional<double> v;
        if (const auto* i = node.as_integer()) {
            v = static_cast<double>(i->get());
        } else if (const auto* f = node.as_floating_point()) {
            v = f->get();
        }
        if (!v) {
            fail(node.source(), fmt::format("`{}` must be a number", key));
        }
        if (!std::isfinite(*v) || *v < min || *v > max) {
            fail(node.source(),
                 fmt::format("`{}` = {} is out of range: give {}..{}", key, *v, min, max));
        }
        return *v;
    }
    // A speed in m/s: 1 to the vessel's top speed.
    double speed(const toml::node& node) const {
        const double v = number(node, "speed", 1.0, 100.0);
        if (v > hull_speed()) {
            fail(node.source(), fmt::format("`speed` = {} m/s is more than the vessels' top speed, "
                                            "{} m/s (full thrust against the water's resistance; "
                                            "sim/README.md, Model and constants)",
                                            v, hull_speed()));
        }
        return v;
    }

    double number(const toml::table& t, std::string_view key, double fallback, double min,
                  double max) const {
        const toml::node* node = t.get(key);
        return node == nullptr ? fallback : number(*node, key, min, max);
    }

    std::uint32_t count(const toml::table& t, std::string_view key, std::uint32_t fallback,
                        std::uint32_t min, std::uint32_t max) const {
        const toml::node* node = t.get(key);
        if (node == nullptr) {
            return fallback;
        }
        const auto* i = node->as_integer();
        if (i == nullptr) {
            fail(node->source(), fmt::format("`{}` must be a whole number", key));
        }
        if (i->get() < min || i->get() > max) {
            fail(node->source(),
                 fmt::format("`{}` = {} is out of range: give {}..{}", key, i->get(), min, max));
        }
        return static_cast<std::uint32_t>(i->get());
    }

    std::string text(const toml::table& t, std::string_view key, std::string fallback) const {
        const toml::node* node = t.get(key);
        if (node == nullptr) {
            return fallback;
        }
        const auto* s = node->as_string();
        if (s == nullptr) {
            fail(node->source(), fmt::format("`{}` must be a string", key));
        }
        // Names and titles are shown in terminals, pages, figures and CSV files: one line of
        // text, of a length people read.
        if (const auto problem = base::find_text_problem(s->get())) {
            fail(node->source(), fmt::format("`{}` has a {}", key, base::describe(*problem)));
        }
        if (s->get().size() > kMaxTextBytes) {
            fail(node->source(), fmt::format("`{}` is longer than {} bytes", key, kMaxTextBytes));
        }
        return s->get();
    }

    Eigen::Vector2d point(const toml::node& node, std::string_view key) const {
        const auto* a = node.as_array();
        if (a == nullptr || a->size() != 2) {
            fail(node.source(), fmt::format("`{}` must be a point [x, y] in metres", key));
        }
        return {number((*a)[0], key, -kMaxCoordinate, kMaxCoordinate),
                number((*a)[1], key, -kMaxCoordinate, kMaxCoordinate)};
    }
    Eigen::Vector2d point(const toml::table& t, std::string_view key,
                          const Eigen::Vector2d& fallback) const {
        const toml::node* node = t.get(key);
        return node == nullptr ? fallback : point(*node, key);
    }

    // A spread: the half-widths of a uniform draw about a point, so neither is negative.
    Eigen::Vector2d spread(const toml::table& t, std::string_view key) const {
        const Eigen::Vector2d s = point(t, key, Eigen::Vector2d::Zero());
        if (s.x() < 0.0 || s.y() < 0.0) {
            fail(t.get(key)->source(), fmt::format("`{}` = [{}, {}]: a spread is the half-width "
                                                   "in x and in y, at least 0",
                                                   key, s.x(), s.y()));
        }
        return s;
    }

    // The array of tables `key` (a [[key]] section), or none.
    // `header` is how the file writes the section ("water.obstacle" for [[water.obstacle]]).
    std::vector<const toml::table*> tables(const toml::table& t, std::string_view key,
                                           std::string_view header) const {
        std::vector<const toml::table*> out;
        const toml::node* node = t.get(key);
        if (node == nullptr) {
            return out;
        }
        const auto* a = node->as_array();
        if (a == nullptr || !a->is_array_of_tables()) {
            fail(node->source(),
                 fmt::format("`{}` must be an array of tables ([[{}]])", key, header));
        }
        for (const toml::node& e : *a) {
            out.push_back(e.as_table());
        }
        return out;
    }

    const toml::table* table(const toml::table& t, std::string_view key) const {
        const toml::node* node = t.get(key);
        if (node != nullptr && node->as_table() == nullptr) {
            fail(node->source(), fmt::format("`{}` must be a table ([{}])", key, key));
        }
        return node == nullptr ? nullptr : node->as_table();
    }

    [[noreturn]] void fail_at(std::uint32_t line, std::uint32_t column,
                              const std::string& what) const {
        throw ScenarioError(file_, line, column, what);
    }

  private:
    std::string file_;
};

// Refuses a dotted key or table name of more than kMaxKeyParts parts before toml++ parses it.
// Outside strings and comments, a dot is counted into the run of dots joined only by key
// characters, blanks and quoted parts; anything else (`=`, brackets, commas, a line's end) ends the
// run. A number has one dot in its run, so only keys reach the bound.
void check_key_depth(const Reader& r, std::string_view text) {
    std::uint32_t line = 1, column = 1;
    int dots = 0;
    std::size_t i = 0;
    auto advance = [&] {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
            ++column; // columns count characters, as toml++'s do
        }
        ++i;
    };
    // Skips a string opened at i by `quote` (one or three of them); escapes in basic strings.
    auto skip_string = [&](char quote) {
        const bool multi = text.substr(i, 3) == std::string(3, quote);
        for (int k = multi ? 3 : 1; k > 0; --k) {
            advance();
        }
        while (i < text.size()) {
            if (quote == '"' && text[i] == '\\') {
                advance();
                if (i < text.size()) {
                    advance();
                }
                continue;
            }
            if (!multi && text[i] == '\n') {
                return; // an unterminated string: toml++ refuses it at this line
            }
            if (text[i] == quote && (!multi || text.substr(i, 3) == std::string(3, quote))) {
                for (int k = multi ? 3 : 1; k > 0; --k) {
                    advance();
                }
                return;
            }
            advance();
        }
    };
    while (i < text.size()) {
        const char c = text[i];
        if (c == '"' || c == '\'') {
            skip_string(c);
        } else if (c == '#') {
            while (i < text.size() && text[i] != '\n') {
                advance();
            }
        } else if (c == '.') {
            if (++dots >= kMaxKeyParts) {
                r.fail_at(
                    line, column,
                    fmt::format("a dotted key or table name of more than {} parts", kMaxKeyParts));
            }
            advance();
        } else {
            const bool joins = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' ||
                               c == '-' || c == ' ' || c == '\t';
            dots = joins ? dots : 0;
            advance();
        }
    }
}

Polygon read_obstacle(const Reader& r, const toml::table& t, std::size_t index) {
    r.only(t, {"name", "points"}, "[[water.obstacle]]");
    Polygon p;
    p.name = r.text(t, "name", fmt::format("obstacle {}", index));
    const toml::node* node = r.required(t, "points", "[[water.obstacle]]");
    const auto* a = node->as_array();
    if (a == nullptr || a->size() < 3 || a->size() > 1000) {
        r.fail(node->source(), "`points` must be an array of 3 to 1000 points [[x, y], ...]");
    }
    for (const toml::node& e : *a) {
        p.points.push_back(r.point(e, "points"));
    }
    const std::size_t n = p.points.size();
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) {
                continue; // neighbours through the closing edge
            }
            if (segments_cross(p.points[i], p.points[(i + 1) % n], p.points[j],
                               p.points[(j + 1) % n])) {
                r.fail(node->source(), fmt::format("obstacle `{}` crosses itself (edges {} and {})",
                                                   p.name, i + 1, j + 1));
            }
        }
    }
    // After the crossing test: a symmetric bow tie's signed area is zero too, and "crosses
    // itself" is what is wrong with it.
    if (std::abs(signed_area2(p)) < 1e-6) {
        r.fail(node->source(), fmt::format("obstacle `{}` has no area", p.name));
    }
    return p;
}

Water read_water(const Reader& r, const toml::table& t) {
    r.only(t, {"x", "y", "obstacle_range", "obstacle"}, "[water]");
    Water w;
    const Eigen::Vector2d x = r.point(*r.required(t, "x", "[water]"), "x");
    const Eigen::Vector2d y = r.point(*r.required(t, "y", "[water]"), "y");
    if (x[1] - x[0] < 100.0) {
        r.fail(t.get("x")->source(), "`x` = [west, east]: the east edge must be at least 100 m "
                                     "east of the west edge");
    }
    if (y[1] - y[0] < 100.0) {
        r.fail(t.get("y")->source(), "`y` = [south, north]: the north edge must be at least "
                                     "100 m north of the south edge");
    }
    w.min = {x[0], y[0]};
    w.max = {x[1], y[1]};
    w.obstacle_range = r.number(t, "obstacle_range", w.obstacle_range, 1.0, 10000.0);
    std::size_t k = 0, points = 0;
    for (const toml::table* o : r.tables(t, "obstacle", "water.obstacle")) {
        w.obstacles.push_back(read_obstacle(r, *o, ++k));
        // One that misses the water is a mistake in its coordinates (kilometres for metres, a
        // lost minus sign), never an obstacle.
        Eigen::Vector2d low = w.obstacles.back().points[0], high = low;
        for (const Eigen::Vector2d& p : w.obstacles.back().points) {
            low = low.cwiseMin(p);
            high = high.cwiseMax(p);
        }
        if ((high.array() <= w.min.array()).any() || (low.array() >= w.max.array()).any()) {
            r.fail(o->get("points")->source(),
                   fmt::format("obstacle `{}` lies outside the water ({}..{} x {}..{} m)",
                               w.obstacles.back().name, w.min.x(), w.max.x(), w.min.y(),
                               w.max.y()));
        }
        points += w.obstacles.back().points.size();
        if (points > kMaxObstaclePoints) {
            r.fail(o->source(), fmt::format("the obstacles have more than {} points in all (every "
                                            "boat measures every edge at every step)",
                                            kMaxObstaclePoints));
        }
    }
    return w;
}

// A place a vessel may start or head for: in the water, outside every obstacle.
void check_place(const Reader& r, const Water& w, const Eigen::Vector2d& p,
                 const toml::source_region& at, std::string_view what) {
    if (p.x() < w.min.x() || p.x() > w.max.x() || p.y() < w.min.y() || p.y() > w.max.y()) {
        r.fail(at, fmt::format("{} ({:.1f}, {:.1f}) is outside the water ({}..{} x {}..{} m)", what,
                               p.x(), p.y(), w.min.x(), w.max.x(), w.min.y(), w.max.y()));
    }
    for (const Polygon& o : w.obstacles) {
        if (inside(o, p)) {
            r.fail(at, fmt::format("{} ({:.1f}, {:.1f}) is inside obstacle `{}`", what, p.x(),
                                   p.y(), o.name));
        }
    }
}

// A place drawn uniformly between centre - spread and centre + spread: its ends in the water
// (a rectangle holds the segment between them), and the segment clear of every obstacle.
void check_spread(const Reader& r, const Water& w, const Eigen::Vector2d& centre,
                  const Eigen::Vector2d& spread, const toml::source_region& at,
                  std::string_view what) {
    const Eigen::Vector2d p = centre - spread, q = centre + spread;
    check_place(r, w, p, at, what);
    check_place(r, w, q, at, what);
    for (const Polygon& o : w.obstacles) {
        if (segment_meets(o, p, q)) {
            r.fail(at, fmt::format("{} may fall inside obstacle `{}`: its spread from ({:.1f}, "
                                   "{:.1f}) to ({:.1f}, {:.1f}) crosses it",
                                   what, o.name, p.x(), p.y(), q.x(), q.y()));
        }
    }
}

Fleet read_fleet(const Reader& r, const toml::table& t, const Water& w, std::size_t index) {
    r.only(t,
           {"name", "count", "start", "step", "start_spread", "goal", "goal_step", "goal_spread",
            "speed", "depart", "depart_step"},
           "[[fleet]]");
    Fleet f;
    f.name = r.text(t, "name", fmt::format("fleet {}", index));
    f.count = r.count(t, "count", 1, 1, kMaxVessels);
    f.start = r.point(*r.required(t, "start", "[[fleet]]"), "start");
    f.goal = r.point(*r.required(t, "goal", "[[fleet]]"), "goal");
    f.step = r.point(t, "step", f.step);
    f.goal_step = r.point(t, "goal_step", f.goal_step);
    f.start_spread = r.spread(t, "start_spread");
    f.goal_spread = r.spread(t, "goal_spread");
    if (const toml::node* speed = t.get("speed")) {
        f.speed = r.speed(*speed);
    }
    f.depart = r.number(t, "depart", f.depart, 0.0, kMaxScenarioSeconds);
    f.depart_step = r.number(t, "depart_step", f.depart_step, 0.0, kMaxScenarioSeconds);
    const double last = f.depart_of(f.count - 1);
    if (last > kMaxScenarioSeconds) {
        r.fail(t.get("depart_step")->source(),
               fmt::format("fleet `{}`: vessel {} departs at {} s, after the longest run ({} s)",
                           f.name, f.count - 1, last, kMaxScenarioSeconds));
    }
    // Every vessel's start and goal, anywhere along its spread, is a place a vessel may be.
    const toml::source_region& at = t.get("start")->source();
    const toml::source_region& goal_at = t.get("goal")->source();
    for (std::uint32_t k = 0; k < f.count; ++k) {
        check_spread(r, w, f.start_of(k), f.start_spread, at,
                     fmt::format("fleet `{}`: vessel {}'s start", f.name, k));
        check_spread(r, w, f.goal_of(k), f.goal_spread, goal_at,
                     fmt::format("fleet `{}`: vessel {}'s goal", f.name, k));
    }
    return f;
}

// Where a fleet's vessel k may start (or head for): a box about its place, half-widths the spread.
struct Region {
    Eigen::Vector2d centre, half;
};
Region start_region(const Fleet& f, std::uint32_t k) {
    return {f.start_of(k), f.start_spread};
}
Region goal_region(const Fleet& f, std::uint32_t k) {
    return {f.goal_of(k), f.goal_spread};
}
// The least distance between a point of one box and a point of the other.
double gap(const Region& a, const Region& b) {
    const Eigen::Vector2d d =
        ((a.centre - b.centre).cwiseAbs() - a.half - b.half).cwiseMax(Eigen::Vector2d::Zero());
    return d.norm();
}

// A boat leaving from rest covers about 50 m in its first 5 s (1,200 N of thrust on 300 kg), so
// one that leaves this much later from the same place finds the first one gone.
constexpr double kDepartClearance = 5.0; // s

// Starts that would be a collision or an arrival as the run begins: two vessels that may start
// within the collision radius of each other and depart less than kDepartClearance apart, or a
// vessel that may start within the arrival radius of its own goal. Refused at the `start` of the
// (later) fleet. Arrivals come at random times and places and are not checked.
void check_starts(const Reader& r, const std::vector<Fleet>& fleets,
                  const std::vector<const toml::table*>& tables) {
    const RunParams run;
    for (std::size_t i = 0; i < fleets.size(); ++i) {
        const Fleet& f = fleets[i];
        const toml::source_region& at = tables[i]->get("start")->source();
        for (std::uint32_t k = 0; k < f.count; ++k) {
            if (gap(start_region(f, k), goal_region(f, k)) < run.arrive_radius) {
                r.fail(at, fmt::format("fleet `{}`: vessel {} may start within {} m of its goal "
                                       "(it would arrive at once)",
                                       f.name, k, run.arrive_radius));
            }
            for (std::size_t j = 0; j <= i; ++j) {
                const Fleet& g = fleets[j];
                for (std::uint32_t l = 0; l < (j == i ? k : g.count); ++l) {
                    const double apart = std::abs(f.depart_of(k) - g.depart_of(l));
                    if (apart < kDepartClearance &&
                        gap(start_region(f, k), start_region(g, l)) < run.collision_radius) {
                        const std::string pair =
                            j == i
                                ? fmt::format("fleet `{}`: vessels {} and {}", f.name, l, k)
                                : fmt::format("fleet `{}`'s vessel {} and fleet `{}`'s vessel {}",
                                              g.name, l, f.name, k);
                        r.fail(at, fmt::format("{} may start within {} m of each other less than "
                                               "{} s apart (a collision as they leave): move the "
                                               "starts (`step`) or the departures (`depart_step`) "
                                               "apart",
                                               pair, run.collision_radius, kDepartClearance));
                    }
                }
            }
        }
    }
}

Arrivals read_arrivals(const Reader& r, const toml::table& t, const Water& w) {
    r.only(t, {"name", "rate", "until", "max", "edges", "inset", "speed"}, "[arrivals]");
    Arrivals a;
    a.name = r.text(t, "name", a.name);
    a.rate = r.number(*r.required(t, "rate", "[arrivals]"), "rate", 1e-6, 100.0);
    a.until = r.number(*r.required(t, "until", "[arrivals]"), "until", 1.0, kMaxScenarioSeconds);
    a.max = r.count(t, "max", kMaxVessels, 1, kMaxVessels);
    a.inset = r.number(t, "inset", a.inset, 0.0, kMaxCoordinate);
    if (2.0 * a.inset >= std::min(w.length(), w.width())) {
        r.fail(t.get("inset")->source(), "`inset` leaves no edge to arrive on: it must be less "
                                         "than half the water's length and width");
    }
    const toml::node* edges = r.required(t, "edges", "[arrivals]");
    const auto* list = edges->as_array();
    if (list == nullptr || list->empty()) {
        r.fail(edges->source(),
               "`edges` must be a list of \"west\", \"east\", \"south\", \"north\"");
    }
    for (const toml::node& e : *list) {
        const auto* s = e.as_string();
        std::optional<Edge> edge;
        for (Edge candidate : {Edge::West, Edge::East, Edge::South, Edge::North}) {
            if (s != nullptr && s->get() == edge_name(candidate)) {
                edge = candidate;
            }
        }
        if (!edge) {
            r.fail(e.source(), "an edge is one of \"west\", \"east\", \"south\", \"north\"");
        }
        if (std::find(a.edges.begin(), a.edges.end(), *edge) != a.edges.end()) {
            r.fail(e.source(), fmt::format("edge \"{}\" is listed twice", edge_name(*edge)));
        }
        a.edges.push_back(*edge);
    }
    if (const toml::node* speed = t.get("speed")) {
        if (speed->is_number()) {
            a.speed_min = a.speed_max = r.speed(*speed);
        } else {
            const auto* range = speed->as_array();
            if (range == nullptr || range->size() != 2) {
                r.fail(speed->source(), "`speed` is a speed in m/s or a range [low, high]");
            }
            a.speed_min = r.speed((*range)[0]);
            a.speed_max = r.speed((*range)[1]);
            if (a.speed_max < a.speed_min) {
                r.fail(speed->source(), fmt::format("`speed` = [{}, {}]: the range is [low, high]",
                                                    a.speed_min, a.speed_max));
            }
        }
    }
    for (Edge e : a.edges) { // the arrivals' start and goal lines stay clear of the obstacles
        const Eigen::Vector2d p = arrival_point(w, e, a.inset, 0.0);
        const Eigen::Vector2d q = arrival_point(w, e, a.inset, 1.0);
        for (const Polygon& o : w.obstacles) {
            if (segment_meets(o, p, q)) {
                r.fail(edges->source(), fmt::format("obstacle `{}` lies on the {} edge's arrival "
                                                    "line ({} m inside it)",
                                                    o.name, edge_name(e), a.inset));
            }
        }
    }
    return a;
}

} // namespace

ScenarioSpec parse_scenario(std::string_view text, const std::string& file) {
    const Reader r(file);
    if (text.size() > kMaxScenarioBytes) {
        r.fail_at(1, 1, fmt::format("the scenario is larger than {} bytes", kMaxScenarioBytes));
    }
    check_key_depth(r, text);
    toml::table doc;
    try {
        doc = toml::parse(text, file);
    } catch (const toml::parse_error& e) {
        r.fail(e.source(), std::string(e.description()));
    }
    r.only(doc, {"name", "title", "description", "rules", "water", "fleet", "arrivals"},
           "the scenario");
    ScenarioSpec s;
    s.name = r.text(doc, "name", std::filesystem::path(file).stem().string());
    s.title = r.text(doc, "title", s.name);
    s.description = r.text(doc, "description", "");
    const std::string rules = r.text(doc, "rules", "colregs");
    s.rules = rules == "paper" ? RoadRules::Paper : RoadRules::Colregs;
    if (rules != "paper" && rules != "colregs") {
        r.fail(doc.get("rules")->source(),
               fmt::format("`rules` = \"{}\": give \"colregs\" (by encounter) or \"paper\" (the "
                           "paper's field for every pair)",
                           rules));
    }
    const toml::table* water = r.table(doc, "water");
    if (water == nullptr) {
        r.fail(doc.source(), "the scenario needs a [water] table (x = [west, east], y = [south, "
                             "north])");
    }
    s.water = read_water(r, *water);
    std::size_t k = 0;
    std::uint32_t vessels = 0;
    const std::vector<const toml::table*> fleet_tables = r.tables(doc, "fleet", "fleet");
    for (const toml::table* f : fleet_tables) {
        s.fleets.push_back(read_fleet(r, *f, s.water, ++k));
        vessels += s.fleets.back().count;
        if (vessels > kMaxVessels) {
            r.fail(f->source(), fmt::format("more than {} vessels (the pairs' dialogues grow as "
                                            "the square)",
                                            kMaxVessels));
        }
    }
    if (const toml::table* a = r.table(doc, "arrivals")) {
        s.arrivals = read_arrivals(r, *a, s.water);
        if (vessels + s.arrivals.max > kMaxVessels) {
            r.fail(a->source(), fmt::format("fleets ({}) and at most `max` = {} arrivals exceed "
                                            "{} vessels: lower `max`",
                                            vessels, s.arrivals.max, kMaxVessels));
        }
    }
    if (s.fleets.empty() && s.arrivals.max == 0) {
        r.fail(doc.source(), "the scenario has no vessels: give a [[fleet]] or [arrivals]");
    }
    check_starts(r, s.fleets, fleet_tables);
    return s;
}

ScenarioSpec load_scenario(const std::filesystem::path& path) {
    auto read = io::read_file(path, kMaxScenarioBytes);
    if (auto* error = std::get_if<io::Error>(&read)) {
        throw base::IoError(error->message);
    }
    return parse_scenario(std::get<std::string>(read), path.string());
}

std::filesystem::path scenarios_dir() {
    return base::resource_dir("scenarios");
}

std::filesystem::path resolve_scenario(const std::string& arg,
                                       const std::filesystem::path& folder) {
    const std::filesystem::path p(arg);
    std::error_code ec;
    if (std::filesystem::exists(p, ec) || p.has_parent_path() || p.has_extension()) {
        return p;
    }
    const std::filesystem::path shipped = folder / (arg + ".toml");
    if (std::filesystem::exists(shipped, ec)) {
        return shipped;
    }
    // Sorted: the directory's order is the file system's, not the same on every machine.
    std::vector<std::string> known;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
        if (entry.path().extension() == ".toml") {
            known.push_back(entry.path().stem().string());
        }
    }
    std::sort(known.begin(), known.end());
    throw base::UsageError(fmt::format(
        "scenario '{}': no such file, nor a shipped scenario ({}){}", arg,
        known.empty() ? fmt::format("none in {}", folder.string())
                      : fmt::format("known: {}; in {}", fmt::join(known, ", "), folder.string()),
        base::did_you_mean(arg, known)));
}

} // namespace culture::sim
