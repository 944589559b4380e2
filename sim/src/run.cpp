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

// Who gives way to whom in a pair, and from how far.
struct Rule {
    std::uint32_t winner = 0, loser = 0;
    bool loser_yields = true;
    double r_act = 0.0;
};

Rule rule_for(const PairVerdict& v, std::uint32_t a, std::uint32_t b, RunKind kind,
              const FieldParams& f) {
    Rule r;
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

// Per-thread scratch of run_world, kept between runs so that a run allocates nothing.
struct Scratch {
    std::vector<BoatState> state;
    std::vector<Eigen::Vector2d> field;
    std::vector<std::uint8_t> active;
    std::vector<Rule> rules;
    std::vector<std::uint8_t> in_collision;
};

} // namespace

void run_world(const Scenario& scenario, const Verdicts& verdicts, RunKind kind,
               const SimParams& params, RunRecord& record) {
    const auto n = static_cast<std::uint32_t>(scenario.boats.size());
    if (verdicts.size() != pair_count(n)) {
        throw std::invalid_argument("run_world: one verdict per pair of boats is needed");
    }
    const RunParams& rp = params.run;
    const FieldParams& fp = params.field;
    const double dt = rp.dt();
    const double r_max2 = fp.r_max * fp.r_max;

    thread_local Scratch scratch;
    scratch.state.assign(n, BoatState{});
    scratch.field.assign(n, Eigen::Vector2d::Zero());
    scratch.active.assign(n, 1);
    scratch.rules.resize(verdicts.size());
    scratch.in_collision.assign(verdicts.size(), 0);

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
        BoatState& s = scratch.state[i];
        const BoatPlan& plan = scenario.boats[i];
        s.position = plan.start;
        const Eigen::Vector2d to_goal = plan.goal - plan.start;
        s.heading = std::atan2(to_goal.y(), to_goal.x());
    }
    for (std::uint32_t a = 0; a < n; ++a) {
        for (std::uint32_t b = a + 1; b < n; ++b) {
            const std::size_t p = pair_index(a, b, n);
            scratch.rules[p] = rule_for(verdicts[p], a, b, kind, fp);
        }
    }

    std::uint32_t remaining = n;
    std::uint32_t step = 0;
    for (; step < rp.max_steps && remaining > 0; ++step) {
        for (Eigen::Vector2d& f : scratch.field) {
            f.setZero();
        }
        // Encounters: dialogues, activations, separations, and the avoidance pushes.
        std::size_t p = 0;
        for (std::uint32_t a = 0; a < n; ++a) {
            for (std::uint32_t b = a + 1; b < n; ++b, ++p) {
                if (!scratch.active[a] || !scratch.active[b]) {
                    continue;
                }
                const BoatState& sa = scratch.state[a];
                const BoatState& sb = scratch.state[b];
                const Eigen::Vector2d offset = sa.position - sb.position;
                const double d2 = offset.squaredNorm();
                if (d2 > r_max2) {
                    continue;
                }
                const double d = std::sqrt(d2);
                PairEvents& ev = record.pairs[p];
                const Rule& rule = scratch.rules[p];
                if (ev.met == kNever) {
                    ev.met = step;
                }
                ev.min_distance = std::min(ev.min_distance, static_cast<float>(d));
                record.min_separation = std::min(record.min_separation, d);
                if (d < rp.collision_radius && !scratch.in_collision[p]) {
                    scratch.in_collision[p] = 1;
                    ++ev.collisions;
                    ++record.collisions;
                } else if (d > 2.0 * rp.collision_radius) {
                    scratch.in_collision[p] = 0;
                }
                if (d < fp.r_crit && ev.critical == kNever) {
                    ev.critical = step;
                }
                if (rule.loser_yields && ev.activated == kNever && d <= rule.r_act) {
                    ev.activated = step;
                }
                if (d <= 0.0) {
                    continue; // no direction to push in
                }
                const bool closing = offset.dot(sa.velocity - sb.velocity) < 0.0;
                const BoatState& winner = scratch.state[rule.winner];
                const BoatState& loser = scratch.state[rule.loser];
                if (ev.activated != kNever && (closing || d < fp.r_crit)) {
                    scratch.field[rule.loser] += repulsion(loser, winner, d, fp);
                }
                if (d < fp.r_crit) {
                    scratch.field[rule.winner] += repulsion(winner, loser, d, fp);
                }
            }
        }
        // Every boat under way steers by its field and moves.
        for (std::uint32_t i = 0; i < n; ++i) {
            if (!scratch.active[i]) {
                continue;
            }
            BoatState& s = scratch.state[i];
            BoatTrack& t = record.boats[i];
            if (step % rp.path_every == 0) {
                t.path.push_back(sample_of(s));
            }
            const Eigen::Vector2d& goal = scenario.boats[i].goal;
            const Eigen::Vector2d field = scratch.field[i] + goal_attraction(s.position, goal, fp);
            step_boat(s, control(s, field, params.control), params.boat, dt);
            t.lat_accel[step] = static_cast<float>(s.lat_accel);
            t.yaw_rate[step] = static_cast<float>(s.yaw_rate);
            if ((goal - s.position).squaredNorm() < rp.arrive_radius * rp.arrive_radius &&
                s.velocity.squaredNorm() < rp.arrive_speed * rp.arrive_speed) {
                t.done_step = step + 1;
                t.path.push_back(sample_of(s));
                scratch.active[i] = 0;
                --remaining;
                ++record.arrived;
            }
        }
    }
    record.steps = step;
    record.hit_step_limit = remaining > 0;
    for (std::uint32_t i = 0; i < n; ++i) {
        if (scratch.active[i]) {
            record.boats[i].path.push_back(sample_of(scratch.state[i]));
        }
    }
}

} // namespace culture::sim
