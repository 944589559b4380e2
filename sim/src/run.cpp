#include "culture/sim/run.h"

#include "culture/sim/controller.h"
#include "culture/sim/encounter.h"
#include "culture/sim/field.h"
#include "culture/sim/obstacle.h"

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
            static_cast<float>(s.heading), static_cast<float>(s.velocity.norm())};
}

// A pair's first meeting: its encounter, and under the colregs rules the overtaker keeps clear
// whatever the dialogue said (encounter.h).
void meet(RoadRules rules, const BoatState& sa, const BoatState& sb, std::uint32_t a,
          std::uint32_t b, PairEvents& ev, PairRule& rule) {
    const EncounterClass c = classify_encounter(sa.position, sa.heading, sb.position, sb.heading);
    ev.encounter = static_cast<std::uint8_t>(c.type);
    ev.give_way = c.give_way;
    if (rules == RoadRules::Colregs && c.type == Encounter::Overtaking) {
        rule.loser = c.give_way == 0 ? a : b;
        rule.winner = c.give_way == 0 ? b : a;
        rule.loser_yields = true;
    }
}

// Encounters of one step: dialogues, activations, separations, collisions, and the avoidance
// pushes into world.field.
void encounters(World& w, RunRecord& record) {
    const RunParams& rp = w.params->run;
    const FieldParams& fp = w.params->field;
    const double r_max2 = fp.r_max * fp.r_max;
    const auto n = static_cast<std::uint32_t>(w.state.size());
    std::size_t p = 0;
    for (std::uint32_t a = 0; a < n; ++a) {
        for (std::uint32_t b = a + 1; b < n; ++b, ++p) {
            if (!w.active[a] || !w.active[b]) {
                continue;
            }
            const BoatState& sa = w.state[a];
            const BoatState& sb = w.state[b];
            const Eigen::Vector2d offset = sa.position - sb.position;
            const double d2 = offset.squaredNorm();
            if (d2 > r_max2) {
                continue;
            }
            const double d = std::sqrt(d2);
            PairEvents& ev = record.pairs[p];
            PairRule& rule = w.rules[p];
            if (ev.met == kNever) {
                ev.met = w.step;
                meet(w.scenario->rules, sa, sb, a, b, ev, rule);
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
            if (d <= 0.0) {
                continue; // no direction to push in
            }
            const bool closing = offset.dot(sa.velocity - sb.velocity) < 0.0;
            const BoatState& winner = w.state[rule.winner];
            const BoatState& loser = w.state[rule.loser];
            if (ev.activated != kNever && (closing || d < fp.r_crit)) {
                w.field[rule.loser] += give_way_push(
                    loser, winner, d, static_cast<Encounter>(ev.encounter), w.scenario->rules, fp);
            }
            if (d < fp.r_crit) {
                w.field[rule.winner] += repulsion(winner, loser, d, fp);
            }
        }
    }
}

} // namespace

void make_world(const Scenario& scenario, const Verdicts& verdicts, RunKind kind,
                const SimParams& params, World& w, RunRecord& record) {
    const auto n = static_cast<std::uint32_t>(scenario.boats.size());
    if (verdicts.size() != pair_count(n)) {
        throw std::invalid_argument("make_world: one verdict per pair of boats is needed");
    }
    const RunParams& rp = params.run;
    w.scenario = &scenario;
    w.params = &params;
    w.state.assign(n, BoatState{});
    w.field.assign(n, Eigen::Vector2d::Zero());
    w.active.assign(n, 0);
    w.control.assign(n, params.control);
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
    for (std::uint32_t i = 0; i < n; ++i) {
        BoatTrack& t = record.boats[i];
        t.path.clear();
        t.path.reserve(rp.max_steps / rp.path_every + 2);
        t.lat_accel.resize(rp.max_steps);
        t.yaw_rate.resize(rp.max_steps);
        t.done_step = kNever;
        t.obstacle_hits = 0;
        BoatState& s = w.state[i];
        const BoatPlan& plan = scenario.boats[i];
        s.position = plan.start;
        const Eigen::Vector2d to_goal = plan.goal - plan.start;
        s.heading = std::atan2(to_goal.y(), to_goal.x());
        w.control[i].top_speed = plan.speed;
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
    const SimParams& params = *w.params;
    const RunParams& rp = params.run;
    if (w.step >= rp.max_steps || w.remaining == 0) {
        return false;
    }
    for (Eigen::Vector2d& f : w.field) {
        f.setZero();
    }
    const auto n = static_cast<std::uint32_t>(w.state.size());
    for (std::uint32_t i = 0; w.waiting > 0 && i < n; ++i) {
        if (record.boats[i].depart_step == w.step) { // enters the water
            w.active[i] = 1;
            --w.waiting;
        }
    }
    encounters(w, record);
    // Every boat under way steers by its field and moves.
    const Water& water = w.scenario->water;
    const bool obstacles = !water.obstacles.empty();
    for (std::uint32_t i = 0; i < n; ++i) {
        if (!w.active[i]) {
            continue;
        }
        BoatState& s = w.state[i];
        BoatTrack& t = record.boats[i];
        const std::uint32_t own_step = w.step - t.depart_step;
        if (own_step % rp.path_every == 0) {
            t.path.push_back(sample_of(s));
        }
        const Eigen::Vector2d& goal = w.scenario->boats[i].goal;
        if (obstacles) {
            add_obstacle_field(w.field[i], s, goal, water, params.field,
                               &w.circulation[std::size_t{i} * water.obstacles.size()]);
        }
        const Eigen::Vector2d field = w.field[i] + goal_attraction(s.position, goal, params.field);
        step_boat(s, control(s, field, w.control[i]), params.boat, rp.dt());
        t.lat_accel[own_step] = static_cast<float>(s.lat_accel);
        t.yaw_rate[own_step] = static_cast<float>(s.yaw_rate);
        if (obstacles) {
            const bool in = obstacle_at(water, s.position) >= 0;
            if (in && !w.in_obstacle[i]) {
                ++t.obstacle_hits;
                ++record.obstacle_hits;
            }
            w.in_obstacle[i] = in ? 1 : 0;
        }
        if ((goal - s.position).squaredNorm() < rp.arrive_radius * rp.arrive_radius &&
            s.velocity.squaredNorm() < rp.arrive_speed * rp.arrive_speed) {
            t.done_step = w.step + 1;
            t.path.push_back(sample_of(s));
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
    for (std::size_t i = 0; i < w.state.size(); ++i) {
        // Under way at the end, or never departed (its start, so that every boat has a path).
        if (w.active[i] || record.boats[i].path.empty()) {
            record.boats[i].path.push_back(sample_of(w.state[i]));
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
