#include "culture/sim/run.h"

#include "culture/sim/controller.h"
#include "culture/sim/field.h"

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
            const PairRule& rule = w.rules[p];
            if (ev.met == kNever) {
                ev.met = w.step;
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
                w.field[rule.loser] += repulsion(loser, winner, d, fp);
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
    w.active.assign(n, 1);
    w.rules.resize(verdicts.size());
    w.in_collision.assign(verdicts.size(), 0);
    w.step = 0;
    w.remaining = n;

    record.kind = kind;
    record.steps = 0;
    record.hit_step_limit = false;
    record.arrived = 0;
    record.collisions = 0;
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
        BoatState& s = w.state[i];
        const BoatPlan& plan = scenario.boats[i];
        s.position = plan.start;
        const Eigen::Vector2d to_goal = plan.goal - plan.start;
        s.heading = std::atan2(to_goal.y(), to_goal.x());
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
    encounters(w, record);
    // Every boat under way steers by its field and moves.
    const auto n = static_cast<std::uint32_t>(w.state.size());
    for (std::uint32_t i = 0; i < n; ++i) {
        if (!w.active[i]) {
            continue;
        }
        BoatState& s = w.state[i];
        BoatTrack& t = record.boats[i];
        if (w.step % rp.path_every == 0) {
            t.path.push_back(sample_of(s));
        }
        const Eigen::Vector2d& goal = w.scenario->boats[i].goal;
        const Eigen::Vector2d field = w.field[i] + goal_attraction(s.position, goal, params.field);
        step_boat(s, control(s, field, params.control), params.boat, rp.dt());
        t.lat_accel[w.step] = static_cast<float>(s.lat_accel);
        t.yaw_rate[w.step] = static_cast<float>(s.yaw_rate);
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
        if (w.active[i]) {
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
