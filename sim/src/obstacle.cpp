#include "culture/sim/obstacle.h"

#include <algorithm>
#include <cmath>

namespace culture::sim {

bool inside(const Polygon& poly, const Eigen::Vector2d& p) {
    bool in = false;
    const auto& v = poly.points;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
        if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
            p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x()) {
            in = !in;
        }
    }
    return in;
}

Eigen::Vector2d nearest_on_outline(const Polygon& poly, const Eigen::Vector2d& p) {
    const auto& v = poly.points;
    Eigen::Vector2d best = v[0];
    double best_d2 = (p - best).squaredNorm();
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Eigen::Vector2d& a = v[i];
        const Eigen::Vector2d edge = v[(i + 1) % v.size()] - a;
        const double len2 = edge.squaredNorm();
        const double t = len2 > 0.0 ? std::clamp((p - a).dot(edge) / len2, 0.0, 1.0) : 0.0;
        const Eigen::Vector2d q = a + t * edge;
        const double d2 = (p - q).squaredNorm();
        if (d2 < best_d2) {
            best_d2 = d2;
            best = q;
        }
    }
    return best;
}

bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
    auto side = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
        const double x = (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
        return (x > 0) - (x < 0);
    };
    return side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0;
}

bool segment_meets(const Polygon& poly, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    if (inside(poly, p) || inside(poly, q)) {
        return true;
    }
    const auto& v = poly.points;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (segments_cross(p, q, v[i], v[(i + 1) % v.size()])) {
            return true;
        }
    }
    return false;
}

double signed_area2(const Polygon& poly) {
    double a = 0.0;
    const auto& p = poly.points;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Eigen::Vector2d& u = p[i];
        const Eigen::Vector2d& w = p[(i + 1) % p.size()];
        a += u.x() * w.y() - w.x() * u.y();
    }
    return a;
}

void add_obstacle_field(Eigen::Vector2d& field, const BoatState& boat, const Eigen::Vector2d& goal,
                        const Water& w, const FieldParams& f, std::int8_t* circulation) {
    const double range = w.obstacle_range;
    const Eigen::Vector2d& position = boat.position;
    const Eigen::Vector2d to_goal = goal - position;
    const double goal_distance = to_goal.norm();
    for (std::size_t k = 0; k < w.obstacles.size(); ++k) {
        const Polygon& o = w.obstacles[k];
        const Eigen::Vector2d q = nearest_on_outline(o, position);
        const Eigen::Vector2d offset = position - q;
        const double d = offset.norm();
        const bool in = inside(o, position);
        if ((d >= range && !in) || d <= 0.0) {
            circulation[k] = 0; // out of its reach: the next approach chooses its side afresh
            continue;
        }
        // The boats' profile on the obstacle's range: zero at the range, the cap at the outline.
        const double depth = in ? 1.0 : (range - d) / range;
        const double strength =
            in ? f.repulsion_cap : std::min(f.repulsion_gain * depth * depth, f.repulsion_cap);
        const Eigen::Vector2d away = (in ? -offset : offset) / d;
        field += strength * away;
        if (goal_distance > 0.0 && to_goal.dot(away) < 0.0) { // the goal lies beyond it
            const Eigen::Vector2d ccw(-away.y(), away.x());   // round it counter-clockwise
            if (circulation[k] == 0) {
                // The side of the goal, kept until the boat is out of reach (chosen afresh at
                // every step, it flips where the goal is dead behind and the boat circles); dead
                // behind, the boat's starboard.
                const double side = ccw.dot(to_goal / goal_distance);
                const Eigen::Vector2d starboard(boat.bow.y(), -boat.bow.x());
                const double choice = std::abs(side) < 0.05 ? ccw.dot(starboard) : side;
                circulation[k] = choice >= 0.0 ? 1 : -1;
            }
            field += strength * static_cast<double>(circulation[k]) * ccw;
        }
    }
}

int obstacle_at(const Water& w, const Eigen::Vector2d& p) {
    for (std::size_t k = 0; k < w.obstacles.size(); ++k) {
        if (inside(w.obstacles[k], p)) {
            return static_cast<int>(k);
        }
    }
    return -1;
}

} // namespace culture::sim
