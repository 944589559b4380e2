#include "culture/sim/run.h"

#include "culture/sim/controller.h"
#include "culture/sim/encounter.h"
#include "culture/sim/field.h"
#include "culture/sim/obstacle.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace culture::sim {

std::string_view run_kind_name(RunKind kind) {
    switch (kind) {
    case RunKind::Nominal:
        return "nominal";
    case RunKind::Subjective:
        return "subjective";
    case RunKind::Objective:
        return "objective";
    }
    return "?";
}

namespace {

PairRule rule_for(const PairVerdict& v, std::uint32_t a, std::uint32_t b, RunKind kind,
                  const FieldParams& f) {
    PairRule r;
    const std::uint8_t side = kind == RunKind::Objective ? v.objective : v.winner;
    r.winner = side == 0 ? a : b;
    r.loser = side == 0 ? b : a;
    r.loser_yields = !(kind == RunKind::Subjective && v.conceded);
    // The paper's Definition "Activation Radius": 2g rings between r_max and r_crit, the loser's
    // field switched on after z of them.
    r.r_act = kind == RunKind::Objective ? f.r_max : f.r_max - v.spent_share * (f.r_max - f.r_crit);
    return r;
}

PathSample sample_of(const BoatState& s) {
    return {static_cast<float>(s.position.x()), static_cast<float>(s.position.y()),
            static_cast<float>(s.heading()), static_cast<float>(s.velocity.norm())};
}

// A pair within r_max not yet classified or still clear: its encounter, from the step it is at
// risk of collision (encounter.h: closest approach within risk_distance), and under the colregs
// rules the overtaker keeps clear whatever the dialogue said.
void classify(RoadRules rules, const BoatState& sa, const BoatState& sb, std::uint32_t a,
              std::uint32_t b, double risk_distance, PairEvents& ev, PairRule& rule) {
    const EncounterClass c = classify_encounter(sa, sb, risk_distance);
    ev.encounter = static_cast<std::uint8_t>(c.type);
    ev.give_way = c.give_way;
    if (rules == RoadRules::Colregs && c.type == Encounter::Overtaking) {
        rule.loser = c.give_way == 0 ? a : b;
        rule.winner = c.give_way == 0 ? b : a;
        rule.loser_yields = true;
    }
}

Lane& lane_of(std::vector<Lane>& by_chunk, std::uint32_t i) {
    return by_chunk[i / kLanes];
}

// Adds a push to boat i's field.
void push(World& w, std::uint32_t i, const Eigen::Vector2d& f) {
    w.field_x[i / kLanes][i % kLanes] += f.x();
    w.field_y[i / kLanes][i % kLanes] += f.y();
}

// Pair p of boats a and b, at distance d (<= r_max): its events, and the avoidance pushes. (Not
// inlined, nor are encounters and move_boats into step_world: each loop then has the registers to
// itself; 6% fewer instructions and about 3% less time, measured with bench_sim.)
[[gnu::noinline]] void encounter(World& w, RunRecord& record, std::uint32_t a, std::uint32_t b,
                                 double d) {
    const RunParams& rp = w.params->run;
    const FieldParams& fp = w.params->field;
    const std::size_t p = pair_index(a, b, w.boat_count);
    PairEvents& ev = record.pairs[p];
    PairRule& rule = w.rules[p];
    if (ev.met == kNever) {
        ev.met = w.step;
    }
    if (ev.encounter == kNoEncounter ||
        ev.encounter == static_cast<std::uint8_t>(Encounter::Clear)) {
        // Most such pairs stay clear: the risk test on the lanes first, the sectors when at risk.
        const BoatLanes &la = w.boats[a / kLanes], &lb = w.boats[b / kLanes];
        const int ia = static_cast<int>(a % kLanes), ib = static_cast<int>(b % kLanes);
        const Eigen::Vector2d dp(lb.px[ib] - la.px[ia], lb.py[ib] - la.py[ia]);
        const Eigen::Vector2d dv(lb.vx[ib] - la.vx[ia], lb.vy[ib] - la.vy[ia]);
        if (at_risk(dp, dv, fp.risk_distance)) {
            classify(w.scenario->rules, w.boat(a), w.boat(b), a, b, fp.risk_distance, ev, rule);
        } else {
            ev.encounter = static_cast<std::uint8_t>(Encounter::Clear);
            ev.give_way = kNobodyGivesWay;
        }
    }
    ev.min_distance = std::min(ev.min_distance, static_cast<float>(d));
    record.min_separation = std::min(record.min_separation, d);
    if (d < rp.collision_radius && !w.in_collision[p]) {
        w.in_collision[p] = 1;
        ++ev.collisions;
        ++record.collisions;
    } else if (d > 2.0 * rp.collision_radius) {
        w.in_collision[p] = 0;
    }
    if (d < fp.r_crit && ev.critical == kNever) {
        ev.critical = w.step;
    }
    if (rule.loser_yields && ev.activated == kNever && d <= rule.r_act) {
        ev.activated = w.step;
    }
    const bool loser_pushed = ev.activated != kNever;
    if (d <= 0.0 || (!loser_pushed && d >= fp.r_crit)) {
        return; // no direction to push in, or no push
    }
    const BoatState sa = w.boat(a), sb = w.boat(b);
    const bool closing = (sa.position - sb.position).dot(sa.velocity - sb.velocity) < 0.0;
    const BoatState& winner = rule.winner == a ? sa : sb;
    const BoatState& loser = rule.winner == a ? sb : sa;
    // Under the colregs rules a clear pair gives no way; inside r_crit both keep apart.
    const bool colregs_clear = w.scenario->rules == RoadRules::Colregs &&
                               ev.encounter == static_cast<std::uint8_t>(Encounter::Clear);
    if (colregs_clear) {
        if (d < fp.r_crit) {
            push(w, rule.loser, w.repulsion(loser, winner, d));
        }
    } else if (loser_pushed && (closing || d < fp.r_crit)) {
        push(w, rule.loser,
             give_way_push(loser, winner, d, static_cast<Encounter>(ev.encounter),
                           w.scenario->rules, w.repulsion));
    }
    if (d < fp.r_crit) {
        push(w, rule.winner, w.repulsion(winner, loser, d));
    }
}

// The pairs that may be within r_max until the boats have moved far: those within r_max + skin
// now, in pair_index order (the order their pushes add up in), and where every boat is.
void list_near_pairs(World& w) {
    const double reach = w.params->field.r_max + w.skin;
    const double reach2 = reach * reach;
    const std::uint32_t n = w.boat_count;
    const double* x = w.x.data();
    const double* y = w.y.data();
    w.near_pairs.clear();
    for (std::uint32_t a = 0; a + 1 < n; ++a) {
        if (!w.active[a]) {
            continue;
        }
        const double xa = x[a], ya = y[a];
        for (std::uint32_t b0 = a + 1; b0 < n; b0 += kLanes) {
            const Lane dx = lanes::load(x + b0) - xa, dy = lanes::load(y + b0) - ya;
            const auto near = dx * dx + dy * dy <= reach2; // padded with +inf: no boat
            for (std::uint32_t l = 0; l < static_cast<std::uint32_t>(kLanes); ++l) {
                if (near[l]) {
                    w.near_pairs.push_back({a, b0 + l}); // reserved: at most every pair
                }
            }
        }
    }
    std::copy(w.x.begin(), w.x.end(), w.listed_x.begin());
    std::copy(w.y.begin(), w.y.end(), w.listed_y.begin());
    w.near_stale = false;
}

// Whether some boat under way has moved skin/2 - 1 m from where it was when the pairs were
// listed. Until then a pair left out (more than r_max + skin apart then) is still more than r_max
// apart: each of its boats has moved less than skin/2 (the metre covers rounding).
bool moved_far(const World& w) {
    const double half = 0.5 * w.skin - 1.0;
    const double half2 = half * half;
    for (std::uint32_t i = 0; i < w.boat_count; ++i) {
        const double dx = w.x[i] - w.listed_x[i], dy = w.y[i] - w.listed_y[i];
        if (w.active[i] && dx * dx + dy * dy > half2) {
            return true;
        }
    }
    return false;
}

// Encounters of one step, pair by pair in pair_index order: the listed pairs (a Verlet list,
// re-listed when a boat departs or has moved far) within r_max.
[[gnu::noinline]] void encounters(World& w, RunRecord& record) {
    const double r_max2 = w.params->field.r_max * w.params->field.r_max;
    const std::uint32_t n = w.boat_count;
    double* x = w.x.data();
    double* y = w.y.data();
    for (std::uint32_t i = 0; i < n; ++i) {
        const BoatLanes& b = w.boats[i / kLanes];
        const bool under_way = w.active[i] != 0;
        // A boat not under way is at x = +inf: out of range of every boat (inf, or NaN for two).
        x[i] = under_way ? b.px[i % kLanes] : std::numeric_limits<double>::infinity();
        y[i] = under_way ? b.py[i % kLanes] : 0.0;
    }
    if (w.near_stale || moved_far(w)) {
        list_near_pairs(w);
    }
    for (const auto& [a, b] : w.near_pairs) {
        const double dx = x[b] - x[a], dy = y[b] - y[a];
        const double d2 = dx * dx + dy * dy;
        if (d2 <= r_max2) {
            encounter(w, record, a, b, std::sqrt(d2));
        }
    }
}

// The obstacles' pushes on the boats under way (obstacle.h), into their fields.
void obstacle_fields(World& w) {
    const Water& water = w.scenario->water;
    for (std::uint32_t i = 0; i < w.boat_count; ++i) {
        if (w.active[i]) {
            const std::uint32_t c = i / kLanes, l = i % kLanes;
            Eigen::Vector2d f(w.field_x[c][l], w.field_y[c][l]);
            add_obstacle_field(f, w.boat(i), w.scenario->boats[i].goal, water, w.params->field,
                               &w.circulation[std::size_t{i} * water.obstacles.size()]);
            w.field_x[c][l] = f.x();
            w.field_y[c][l] = f.y();
        }
    }
}

// Keeps the state of the lanes of chunk c not under way (past the last boat, or not in the water)
// as it was before the step.
template <class Chunk>
void keep_idle(const World& w, std::uint32_t c, Chunk& b, const Chunk& before) {
    for (int l = 0; l < kLanes; ++l) {
        const std::uint32_t i = c * kLanes + static_cast<std::uint32_t>(l);
        if (i >= w.boat_count || !w.active[i]) {
            kernel::put(b, l, kernel::get(before, l));
        }
    }
}

// How many of chunk c's lanes are under way this step (into lanes_under_way).
std::uint8_t count_under_way(World& w, std::uint32_t c) {
    std::uint8_t under_way = 0;
    for (std::uint32_t i = c * kLanes; i < std::min((c + 1) * kLanes, w.boat_count); ++i) {
        under_way = static_cast<std::uint8_t>(under_way + w.active[i]);
    }
    w.lanes_under_way[c] = under_way;
    return under_way;
}

// Chunk c's commands, then (second pass) its step: the narrow path's unit of work.
void command_chunk(World& w, std::uint32_t c) {
    const BoatLanes& b = w.boats[c];
    Lane fx = w.field_x[c], fy = w.field_y[c];
    kernel::add_goal_attraction(b.px, b.py, w.goal_x[c], w.goal_y[c], w.constants, fx, fy);
    w.commands[c] = kernel::control(b, fx, fy, w.top_speed[c], w.constants);
}
void step_chunk(World& w, std::uint32_t c) {
    const std::uint8_t under_way = w.lanes_under_way[c];
    if (under_way == kLanes) {
        kernel::step(w.boats[c], w.commands[c], w.constants);
    } else if (under_way > 0) {
        BoatLanes& b = w.boats[c];
        const BoatLanes before = b;
        kernel::step(b, w.commands[c], w.constants);
        keep_idle(w, c, b, before);
    }
}

// Every boat under way steers by its field (plus its goal's attraction) and moves, kLanes
// boats at a time; the lanes of boats not under way keep their state. In two passes over the
// chunks, the commands then the steps: a chunk's arithmetic is one long chain of dependent
// operations, and the chunks of a pass are independent, so the CPU overlaps them.
[[gnu::flatten, gnu::noinline]] void move_boats_narrow(World& w) {
    const auto chunks = static_cast<std::uint32_t>(w.boats.size());
    for (std::uint32_t c = 0; c < chunks; ++c) {
        if (count_under_way(w, c) > 0) {
            command_chunk(w, c);
        }
    }
    for (std::uint32_t c = 0; c < chunks; ++c) {
        step_chunk(w, c);
    }
}

#if CULTURE_SIM_WIDE_PATH
// The wide path: two chunks (four boats) in one AVX register, the same kernels on lanes::Wide.
// Every operation is the narrow path's IEEE operation on more lanes (and -ffp-contract=off holds
// here too: no fused multiply-add), so each boat gets the same bits (trial_test runs both).
using Wide = lanes::Wide;

#define CULTURE_SIM_WIDE [[gnu::target("avx2"), gnu::always_inline]] inline

CULTURE_SIM_WIDE Wide join(const Lane& lo, const Lane& hi) {
    return __builtin_shufflevector(lo, hi, 0, 1, 2, 3);
}
CULTURE_SIM_WIDE void split(const Wide& v, Lane& lo, Lane& hi) {
    lo = __builtin_shufflevector(v, v, 0, 1);
    hi = __builtin_shufflevector(v, v, 2, 3);
}
CULTURE_SIM_WIDE kernel::Boats<Wide> join(const BoatLanes& lo, const BoatLanes& hi) {
    return {join(lo.px, hi.px),
            join(lo.py, hi.py),
            join(lo.vx, hi.vx),
            join(lo.vy, hi.vy),
            join(lo.bx, hi.bx),
            join(lo.by, hi.by),
            join(lo.yaw_rate, hi.yaw_rate),
            join(lo.rudder, hi.rudder),
            join(lo.long_accel, hi.long_accel),
            join(lo.lat_accel, hi.lat_accel)};
}
CULTURE_SIM_WIDE void split(const kernel::Boats<Wide>& v, BoatLanes& lo, BoatLanes& hi) {
    split(v.px, lo.px, hi.px);
    split(v.py, lo.py, hi.py);
    split(v.vx, lo.vx, hi.vx);
    split(v.vy, lo.vy, hi.vy);
    split(v.bx, lo.bx, hi.bx);
    split(v.by, lo.by, hi.by);
    split(v.yaw_rate, lo.yaw_rate, hi.yaw_rate);
    split(v.rudder, lo.rudder, hi.rudder);
    split(v.long_accel, lo.long_accel, hi.long_accel);
    split(v.lat_accel, lo.lat_accel, hi.lat_accel);
}

[[gnu::target("avx2"), gnu::flatten, gnu::noinline]] void move_boats_wide(World& w) {
    const kernel::Constants<Wide> k(w.model, w.params->control, w.params->field);
    const auto chunks = static_cast<std::uint32_t>(w.boats.size());
    const std::uint32_t pairs = chunks / 2;
    for (std::uint32_t c = 0; c < chunks; ++c) {
        count_under_way(w, c);
    }
    for (std::uint32_t q = 0; q < pairs; ++q) {
        const std::uint32_t c = 2 * q;
        if (w.lanes_under_way[c] + w.lanes_under_way[c + 1] > 0) {
            const kernel::Boats<Wide> b = join(w.boats[c], w.boats[c + 1]);
            Wide fx = join(w.field_x[c], w.field_x[c + 1]);
            Wide fy = join(w.field_y[c], w.field_y[c + 1]);
            kernel::add_goal_attraction(b.px, b.py, join(w.goal_x[c], w.goal_x[c + 1]),
                                        join(w.goal_y[c], w.goal_y[c + 1]), k, fx, fy);
            const kernel::Commands<Wide> cmd =
                kernel::control(b, fx, fy, join(w.top_speed[c], w.top_speed[c + 1]), k);
            split(cmd.throttle, w.commands[c].throttle, w.commands[c + 1].throttle);
            split(cmd.brake, w.commands[c].brake, w.commands[c + 1].brake);
            split(cmd.rudder, w.commands[c].rudder, w.commands[c + 1].rudder);
        }
    }
    if (chunks % 2 != 0 && w.lanes_under_way[chunks - 1] > 0) {
        command_chunk(w, chunks - 1);
    }
    for (std::uint32_t q = 0; q < pairs; ++q) {
        const std::uint32_t c = 2 * q;
        const int under_way = w.lanes_under_way[c] + w.lanes_under_way[c + 1];
        if (under_way == 0) {
            continue;
        }
        kernel::Boats<Wide> b = join(w.boats[c], w.boats[c + 1]);
        const kernel::Commands<Wide> cmd = {
            join(w.commands[c].throttle, w.commands[c + 1].throttle),
            join(w.commands[c].brake, w.commands[c + 1].brake),
            join(w.commands[c].rudder, w.commands[c + 1].rudder)};
        if (under_way == 2 * kLanes) {
            kernel::step(b, cmd, k);
            split(b, w.boats[c], w.boats[c + 1]);
        } else {
            const BoatLanes before_lo = w.boats[c], before_hi = w.boats[c + 1];
            kernel::step(b, cmd, k);
            split(b, w.boats[c], w.boats[c + 1]);
            keep_idle(w, c, w.boats[c], before_lo);
            keep_idle(w, c + 1, w.boats[c + 1], before_hi);
        }
    }
    if (chunks % 2 != 0) {
        step_chunk(w, chunks - 1);
    }
}
#undef CULTURE_SIM_WIDE

bool cpu_has_wide() {
    return __builtin_cpu_supports("avx2");
}
#else
void move_boats_wide(World& w) {
    move_boats_narrow(w);
}
bool cpu_has_wide() {
    return false;
}
#endif

void move_boats(World& w) {
    if (w.wide) {
        move_boats_wide(w);
    } else {
        move_boats_narrow(w);
    }
}

} // namespace

BoatState World::boat(std::uint32_t i) const {
    return kernel::get(boats[i / kLanes], static_cast<int>(i % kLanes));
}

void make_world(const Scenario& scenario, const Verdicts& verdicts, RunKind kind,
                const SimParams& params, World& w, RunRecord& record) {
    const auto n = static_cast<std::uint32_t>(scenario.boats.size());
    if (verdicts.size() != pair_count(n)) {
        throw std::invalid_argument("make_world: one verdict per pair of boats is needed");
    }
    const RunParams& rp = params.run;
    const std::uint32_t chunks = (n + kLanes - 1) / kLanes;
    w.scenario = &scenario;
    w.params = &params;
    w.model = BoatModel(params.boat, rp.dt());
    w.constants = kernel::Constants<Lane>(w.model, params.control, params.field);
    w.repulsion = Repulsion(params.field);
    w.wide = cpu_has_wide();
    w.boat_count = n;
    w.boats.resize(chunks);
    w.goal_x.assign(chunks, Lane{});
    w.goal_y.assign(chunks, Lane{});
    w.top_speed.assign(chunks, Lane{});
    w.commands.resize(chunks);
    w.lanes_under_way.resize(chunks);
    w.field_x.resize(chunks);
    w.field_y.resize(chunks);
    // Padded: encounters reads kLanes at a time (every pad at +inf: no boat).
    w.x.assign(n + kLanes, std::numeric_limits<double>::infinity());
    w.y.assign(n + kLanes, 0.0);
    w.active.assign(n, 0);
    w.skin = kNearSkin;
    w.near_pairs.clear();
    w.near_pairs.reserve(pair_count(n));
    w.listed_x.assign(n + kLanes, 0.0);
    w.listed_y.assign(n + kLanes, 0.0);
    w.near_stale = true;
    w.sample_in.assign(n, 0);
    w.rules.resize(verdicts.size());
    w.in_collision.assign(verdicts.size(), 0);
    w.in_obstacle.assign(n, 0);
    w.circulation.assign(std::size_t{n} * scenario.water.obstacles.size(), 0);
    w.step = 0;
    w.remaining = n;
    w.waiting = n;

    record.kind = kind;
    record.steps = 0;
    record.hit_step_limit = false;
    record.arrived = 0;
    record.collisions = 0;
    record.obstacle_hits = 0;
    record.min_separation = std::numeric_limits<double>::infinity();
    record.boats.resize(n);
    record.pairs.assign(verdicts.size(), PairEvents{});
    for (std::uint32_t c = 0; c < chunks; ++c) {
        for (int l = 0; l < kLanes; ++l) {
            kernel::put(w.boats[c], l, BoatState{});
        }
    }
    for (std::uint32_t i = 0; i < n; ++i) {
        BoatTrack& t = record.boats[i];
        t.path.clear();
        t.path.reserve(rp.max_steps / rp.path_every + 2);
        t.lat_accel.resize(rp.max_steps);
        t.yaw_rate.resize(rp.max_steps);
        t.done_step = kNever;
        t.obstacle_hits = 0;
        const BoatPlan& plan = scenario.boats[i];
        BoatState s;
        s.position = plan.start;
        const Eigen::Vector2d to_goal = plan.goal - plan.start;
        if (to_goal.squaredNorm() > 0.0) { // else east, the heading 0
            s.bow = to_goal.normalized();
        }
        kernel::put(w.boats[i / kLanes], static_cast<int>(i % kLanes), s);
        lane_of(w.goal_x, i)[i % kLanes] = plan.goal.x();
        lane_of(w.goal_y, i)[i % kLanes] = plan.goal.y();
        lane_of(w.top_speed, i)[i % kLanes] = plan.speed;
        const double depart = std::round(plan.depart * rp.hz);
        t.depart_step = depart < rp.max_steps ? static_cast<std::uint32_t>(depart) : kNever;
    }
    for (std::uint32_t a = 0; a < n; ++a) {
        for (std::uint32_t b = a + 1; b < n; ++b) {
            const std::size_t p = pair_index(a, b, n);
            w.rules[p] = rule_for(verdicts[p], a, b, kind, params.field);
        }
    }
}

bool step_world(World& w, RunRecord& record) {
    const RunParams& rp = w.params->run;
    if (w.step >= rp.max_steps || w.remaining == 0) {
        return false;
    }
    const std::uint32_t n = w.boat_count;
    for (std::uint32_t i = 0; w.waiting > 0 && i < n; ++i) {
        if (record.boats[i].depart_step == w.step) { // enters the water
            w.active[i] = 1;
            w.sample_in[i] = 0;
            --w.waiting;
            w.near_stale = true;
        }
    }
    for (std::size_t c = 0; c < w.boats.size(); ++c) {
        w.field_x[c] = Lane{};
        w.field_y[c] = Lane{};
    }
    encounters(w, record);
    const Water& water = w.scenario->water;
    if (!water.obstacles.empty()) {
        obstacle_fields(w);
    }
    for (std::uint32_t i = 0; i < n; ++i) {
        // Every path_every steps of its own from its departure (a countdown: no division).
        if (w.active[i] && w.sample_in[i]-- == 0) {
            record.boats[i].path.push_back(sample_of(w.boat(i)));
            w.sample_in[i] = rp.path_every - 1;
        }
    }
    move_boats(w);
    for (std::uint32_t i = 0; i < n; ++i) {
        if (!w.active[i]) {
            continue;
        }
        const BoatLanes& b = w.boats[i / kLanes];
        const std::uint32_t l = i % kLanes;
        BoatTrack& t = record.boats[i];
        const std::uint32_t own_step = w.step - t.depart_step;
        t.lat_accel[own_step] = static_cast<float>(b.lat_accel[l]);
        t.yaw_rate[own_step] = static_cast<float>(b.yaw_rate[l]);
        if (!water.obstacles.empty()) {
            const bool in = obstacle_at(water, {b.px[l], b.py[l]}) >= 0;
            if (in && !w.in_obstacle[i]) {
                ++t.obstacle_hits;
                ++record.obstacle_hits;
            }
            w.in_obstacle[i] = in ? 1 : 0;
        }
        const double dx = w.goal_x[i / kLanes][l] - b.px[l], dy = w.goal_y[i / kLanes][l] - b.py[l];
        if (dx * dx + dy * dy < rp.arrive_radius * rp.arrive_radius &&
            b.vx[l] * b.vx[l] + b.vy[l] * b.vy[l] < rp.arrive_speed * rp.arrive_speed) {
            t.done_step = w.step + 1;
            t.path.push_back(sample_of(w.boat(i)));
            w.active[i] = 0;
            --w.remaining;
            ++record.arrived;
        }
    }
    ++w.step;
    return true;
}

void finish_world(const World& w, RunRecord& record) {
    record.steps = w.step;
    record.hit_step_limit = w.remaining > 0;
    for (std::uint32_t i = 0; i < w.boat_count; ++i) {
        // Under way at the end, or never departed (its start, so that every boat has a path).
        if (w.active[i] || record.boats[i].path.empty()) {
            record.boats[i].path.push_back(sample_of(w.boat(i)));
        }
    }
}

void run_world(const Scenario& scenario, const Verdicts& verdicts, RunKind kind,
               const SimParams& params, World& world, RunRecord& record) {
    make_world(scenario, verdicts, kind, params, world, record);
    while (step_world(world, record)) {
    }
    finish_world(world, record);
}

} // namespace culture::sim
