#pragma once
// One run of the world: every boat steps at the fixed rate under its field until all are done
// (near their goal and slow) or the step limit is reached. The rules of right of way depend on
// the run's kind:
//   Nominal     the dialogue's loser avoids the winner from the activation radius
//               r_act = r_max - z/(2g) (r_max - r_crit) on; the winner diverts inside r_crit;
//   Subjective  as Nominal, but a loser that conceded for privacy (agree to disagree) does not
//               give way;
//   Objective   omega decides every conflict at cost 0, so the loser avoids from r_max.
// A dialogue happens (is recorded) when a pair first comes within r_max. A field stays active
// until the pair is out of r_max; a boat is pushed only while the pair closes in, or inside
// r_crit, so that it returns to its course once the other boat is passed. How the loser's push is
// steered follows the pair's encounter and the scenario's rules of the road (encounter.h), and
// under the colregs rules an overtaker keeps clear whatever its dialogue said. A boat is in the
// water from its departure (scenario.h) until it arrives; obstacles repel it (obstacle.h) and
// entering one is a collision.
//
// A run is split in three: make_world (the boats at their starts, each pair's rule), step_world
// (one 20 Hz step: encounters, fields, boats moved, recorded), finish_world (the last positions).
// World and RunRecord hold all buffers, in the caller's workspace (no hidden thread-local state):
// reuse one of each per thread and a run allocates nothing.

#include "culture/sim/boat.h"
#include "culture/sim/field.h"
#include "culture/sim/kernel.h"
#include "culture/sim/params.h"
#include "culture/sim/scenario.h"
#include "culture/sim/verdict.h"

#include <array>
#include <cstdint>
#include <limits>
#include <string_view>
#include <utility>
#include <vector>

namespace culture::sim {

enum class RunKind : std::uint8_t { Nominal, Subjective, Objective };
inline constexpr std::array<RunKind, 3> kRunKinds{RunKind::Nominal, RunKind::Subjective,
                                                  RunKind::Objective};
std::string_view run_kind_name(RunKind kind); // "nominal", "subjective", "objective"

inline constexpr std::uint32_t kNever = std::numeric_limits<std::uint32_t>::max();

struct PathSample {
    float x, y, heading, speed;
};

struct BoatTrack {
    std::vector<PathSample> path;     // every path_every steps from its departure, plus the last
    std::vector<float> lat_accel;     // m/s^2 per step while under way, from its departure
    std::vector<float> yaw_rate;      // rad/s per step while under way, from its departure
    std::uint32_t depart_step = 0;    // step at which it entered the water
    std::uint32_t done_step = kNever; // step at which it arrived
    std::uint32_t obstacle_hits = 0;  // entries into an obstacle
};

inline constexpr std::uint8_t kNoEncounter = 0xFF;

struct PairEvents {
    std::uint32_t met = kNever;       // first step within r_max (the dialogue)
    std::uint32_t activated = kNever; // step the loser's avoidance began
    std::uint32_t critical = kNever;  // first step within r_crit
    float min_distance = std::numeric_limits<float>::infinity();
    std::uint32_t collisions = 0;
    std::uint8_t encounter = kNoEncounter; // an Encounter (encounter.h), when met
    std::uint8_t give_way = 0;             // who keeps clear by COLREGs (EncounterClass)
};

struct RunRecord {
    RunKind kind = RunKind::Nominal;
    std::uint32_t steps = 0;         // steps simulated
    bool hit_step_limit = false;     // some boat had not arrived at max_steps
    std::uint32_t arrived = 0;       // boats done
    std::uint32_t collisions = 0;    // entries into collision_radius, all pairs
    std::uint32_t obstacle_hits = 0; // entries into an obstacle, all boats
    double min_separation = std::numeric_limits<double>::infinity();
    std::vector<BoatTrack> boats;
    std::vector<PairEvents> pairs; // by pair_index
};

// Who gives way to whom in a pair in a run, and from how far.
struct PairRule {
    std::uint32_t winner = 0, loser = 0;
    bool loser_yields = true;
    double r_act = 0.0; // m, the loser's activation radius
};

// The boats stepped together (kernel.h, lanes.h).
inline constexpr int kLanes = lanes::kWidth;
using Lane = lanes::Lane;
using BoatLanes = kernel::Boats<Lane>;

// m: the default skin of the near pairs' list (World). Boats make at most 1.7 m a step, so a
// boat moves skin/2 in about 60 steps at the least.
inline constexpr double kNearSkin = 100.0;

// The state of one run under way. Boat i is lane i % kLanes of chunk i / kLanes; lanes past the
// last boat are never under way.
struct World {
    const Scenario* scenario = nullptr;
    const SimParams* params = nullptr;
    kernel::Constants<Lane> constants; // of params, the vessel's at the run's step
    Repulsion repulsion;               // params->field's
    BoatModel model;                   // params->boat's at the run's step
    // The boats moved four at a time (AVX2, where the build has the wide path, lanes.h, and the
    // CPU has AVX2: make_world decides) or two at a time; the same bits either way.
    bool wide = false;
    std::uint32_t boat_count = 0;
    std::vector<BoatLanes> boats;                 // by chunk
    std::vector<Lane> goal_x, goal_y;             // by chunk
    std::vector<Lane> top_speed;                  // by chunk: the boats' own (scenario.h)
    std::vector<Lane> field_x, field_y;           // this step's pushes, by chunk
    std::vector<kernel::Commands<Lane>> commands; // this step's, by chunk
    std::vector<std::uint8_t> lanes_under_way;    // this step's, by chunk
    std::vector<double> x, y;         // this step's positions by boat, x = +inf when not under way
    std::vector<std::uint8_t> active; // under way, by boat
    // The pairs whose distance is taken each step (run.cpp): those within r_max + skin when
    // listed, with every boat's position then; listed again once a boat departs or has moved
    // skin/2. Any skin gives the same encounters; +inf lists every pair.
    double skin = kNearSkin;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> near_pairs; // in pair_index order
    std::vector<double> listed_x, listed_y;
    bool near_stale = true;
    std::vector<std::uint32_t> sample_in; // steps to its next path sample, by boat
    std::vector<PairRule> rules;          // by pair_index
    std::vector<std::uint8_t> in_collision;
    std::vector<std::uint8_t> in_obstacle; // by boat
    std::vector<std::int8_t> circulation;  // by boat x obstacle: the side it passes (obstacle.h)
    std::uint32_t step = 0, remaining = 0;
    std::uint32_t waiting = 0; // boats not yet departed

    BoatState boat(std::uint32_t i) const; // boat i's state
};

// The world of run `kind` at step 0, and `record` emptied for it. Throws std::invalid_argument
// unless there is one verdict per pair of boats.
void make_world(const Scenario& scenario, const Verdicts& verdicts, RunKind kind,
                const SimParams& params, World& world, RunRecord& record);
// One step; false (and nothing done) once every boat is done or the step limit is reached.
bool step_world(World& world, RunRecord& record);
// Records the end of the run: steps, whether the limit was reached, the last positions.
void finish_world(const World& world, RunRecord& record);

// The whole run: make_world, step_world until it stops, finish_world.
void run_world(const Scenario& scenario, const Verdicts& verdicts, RunKind kind,
               const SimParams& params, World& world, RunRecord& record);

} // namespace culture::sim
