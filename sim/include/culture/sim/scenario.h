#pragma once
// A scenario: the water (a rectangle, obstacles as polygons), the vessels (fleets placed by a
// rule, and Poisson arrivals from the edges), and which rules of the road apply. A ScenarioSpec is
// what a scenario file says (scenario_file.h reads one; sim/README.md "Scenario files" documents
// the format); draw_scenario turns it into one trial's Scenario, deterministic in the trial seed:
// the fleets' spreads come from the trial's Scenario stream, the arrivals from its Spawn stream
// (culture/base/seeds.h). The paper's head-on parade is the file sim/scenarios/parade.toml.

#include "culture/sim/params.h"

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace culture::sim {

// How a pair's avoidance is steered (run.h decides who gives way, from the dialogue).
enum class RoadRules : std::uint8_t {
    Paper,   // the paper's field for every pair: a push turned to starboard in the head-on cone
    Colregs, // by the pair's encounter (encounter.h): head-on, crossing or overtaking
};

struct Polygon {
    std::string name;
    std::vector<Eigen::Vector2d> points; // m, at least 3, not self-intersecting
};

struct Water {
    Eigen::Vector2d min{0.0, -1000.0};    // m, south-west corner
    Eigen::Vector2d max{20000.0, 1000.0}; // m, north-east corner
    std::vector<Polygon> obstacles;       // boats avoid them; entering one is a collision
    double obstacle_range = 300.0;        // m, an obstacle's field reaches this far
    double length() const { return max.x() - min.x(); }
    double width() const { return max.y() - min.y(); }
};

// Vessels placed by a rule: vessel k (0-based) starts at start + k step + u spread_start and heads
// for goal + k goal_step + u' spread_goal, u and u' uniform in [-1, 1] (drawn in that order, vessel
// by vessel, fleet by fleet), departing at depart + k depart_step seconds.
struct Fleet {
    std::string name;
    std::uint32_t count = 1;
    Eigen::Vector2d start{0.0, 0.0}, step{0.0, 0.0}, start_spread{0.0, 0.0};
    Eigen::Vector2d goal{0.0, 0.0}, goal_step{0.0, 0.0}, goal_spread{0.0, 0.0};
    double speed = ControlParams{}.top_speed; // m/s, the controller's top speed
    double depart = 0.0;                      // s
    double depart_step = 0.0;                 // s

    // Vessel k's start and goal before their spreads, and its departure (s): the rule above.
    Eigen::Vector2d start_of(std::uint32_t k) const {
        return start + step * static_cast<double>(k);
    }
    Eigen::Vector2d goal_of(std::uint32_t k) const {
        return goal + goal_step * static_cast<double>(k);
    }
    double depart_of(std::uint32_t k) const {
        return depart + static_cast<double>(k) * depart_step;
    }
};

enum class Edge : std::uint8_t { West, East, South, North };

// Poisson arrivals: inter-arrival times exponential at `rate` per second until `until` seconds or
// `max` vessels; each picks an edge of `edges` uniformly, a start uniform along it `inset` from
// the corners and the edge, and a goal likewise on another of `edges` (the opposite edge when
// only one is given); its speed is uniform in [speed_min, speed_max].
struct Arrivals {
    std::string name = "arrivals";
    double rate = 0.0; // 0: none
    double until = 0.0;
    std::uint32_t max = 0;
    std::vector<Edge> edges;
    double inset = 200.0;
    double speed_min = ControlParams{}.top_speed, speed_max = ControlParams{}.top_speed;
};

struct ScenarioSpec {
    std::string name;  // short, for files and tables ("parade")
    std::string title; // for people ("head-on parade")
    std::string description;
    RoadRules rules = RoadRules::Paper; // a file's default is colregs (scenario_file.h)
    Water water;
    std::vector<Fleet> fleets;
    Arrivals arrivals;
};

// Every vessel a scenario may have (fleets and arrivals): the pairs' dialogues grow as its square.
inline constexpr std::uint32_t kMaxVessels = 256;
// The latest departure or arrival, s: the longest run (study.h's kMaxStepLimit at 20 Hz). A
// vessel that would enter the water later never sails.
inline constexpr double kMaxScenarioSeconds = 6000.0;

// The content's identity: every value that changes a trial (not the name, title or description),
// so a study resumes and merges by it.
std::uint64_t scenario_hash(const ScenarioSpec& spec);

std::string_view road_rules_name(RoadRules rules); // "paper", "colregs"
std::string_view edge_name(Edge edge);             // "west", "east", "south", "north"

struct BoatPlan {
    Eigen::Vector2d start;
    Eigen::Vector2d goal;
    std::uint32_t fleet = 0; // index in the spec's fleets; fleets.size() for the arrivals
    double speed = ControlParams{}.top_speed; // m/s
    double depart = 0.0;                      // s
};

// One trial's water and vessels.
struct Scenario {
    RoadRules rules = RoadRules::Paper;
    Water water;
    std::vector<std::string> fleet_names; // the fleets', then the arrivals'
    std::vector<BoatPlan> boats;
};

// The water as text, for a study's store (the fact `scenario_water`, which `culture report` draws
// under the paths): "water X0 Y0 X1 Y1", then one line per obstacle, "obstacle\tNAME\tX Y X Y ..."
// (metres, shortest exact decimals; a name has no tab nor line break: scenario_file.h).
std::string water_text(const Water& water);
// Its inverse; std::invalid_argument for anything water_text does not write.
Water water_from_text(std::string_view text);

// A point of an arrival's line on `edge`: `inset` inside the edge and from the corners, at u in
// [0, 1] along it (from the south or west end).
Eigen::Vector2d arrival_point(const Water& water, Edge edge, double inset, double u);

// Deterministic in `trial_seed` (base::trial_seed(run seed, trial)).
Scenario draw_scenario(const ScenarioSpec& spec, std::uint64_t trial_seed);

} // namespace culture::sim
