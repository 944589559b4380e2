#include "culture/sim/encounter.h"

#include <algorithm>
#include <cmath>

namespace culture::sim {

std::string_view encounter_name(Encounter type) {
    switch (type) {
    case Encounter::HeadOn:
        return "head-on";
    case Encounter::Crossing:
        return "crossing";
    case Encounter::Overtaking:
        return "overtaking";
    case Encounter::Clear:
        return "clear";
    }
    return "?";
}

double relative_bearing(const Eigen::Vector2d& self, double heading, const Eigen::Vector2d& other) {
    const Eigen::Vector2d to = other - self;
    return wrap_angle(std::atan2(to.y(), to.x()) - heading);
}

bool at_risk(const BoatState& a, const BoatState& b, double cpa_limit) {
    return at_risk(b.position - a.position, b.velocity - a.velocity, cpa_limit);
}

bool at_risk(const Eigen::Vector2d& dp, const Eigen::Vector2d& dv, double cpa_limit) {
    const double approach = -dp.dot(dv); // range x closing speed
    const double range2 = dp.squaredNorm();
    // Closing by kMinClosingSpeed: approach / range >= kMinClosingSpeed, without the root.
    if (approach <= 0.0 || approach * approach < kMinClosingSpeed * kMinClosingSpeed * range2) {
        return false;
    }
    // The closest approach, at t = approach / |dv|^2 > 0: |dp + t dv|^2 = range2 - approach t.
    const double cpa2 = range2 - approach * approach / dv.squaredNorm();
    return cpa2 <= cpa_limit * cpa_limit;
}

EncounterClass classify_encounter(const BoatState& a, const BoatState& b, double cpa_limit) {
    if (!at_risk(a, b, cpa_limit)) {
        return {Encounter::Clear, kNobodyGivesWay};
    }
    const Eigen::Vector2d &pa = a.position, &pb = b.position;
    const double ha = a.heading(), hb = b.heading();
    const double b_from_a = relative_bearing(pa, ha, pb);
    const double a_from_b = relative_bearing(pb, hb, pa);
    const double course = std::abs(wrap_angle(hb - ha)); // 0: same course, pi: reciprocal
    constexpr double kSameCourse = std::numbers::pi - kAbaftBeam;
    if (course < kSameCourse) {
        // The overtaker comes up from abaft the other's beam, faster along the other's track.
        if (std::abs(b_from_a) > kAbaftBeam && b.velocity.dot(a.bow) > a.velocity.dot(a.bow)) {
            return {Encounter::Overtaking, 1};
        }
        if (std::abs(a_from_b) > kAbaftBeam && a.velocity.dot(b.bow) > b.velocity.dot(b.bow)) {
            return {Encounter::Overtaking, 0};
        }
    }
    constexpr double kBeam = std::numbers::pi / 2.0;
    if (course > std::numbers::pi - kHeadOnTolerance && std::abs(b_from_a) < kBeam &&
        std::abs(a_from_b) < kBeam) {
        return {Encounter::HeadOn, kBothGiveWay};
    }
    // The give-way vessel has the other on its starboard side (a negative bearing): the one that
    // sees the other further to starboard.
    return {Encounter::Crossing, static_cast<std::uint8_t>(b_from_a <= a_from_b ? 0 : 1)};
}

Eigen::Vector2d colregs_push(const BoatState& self, const BoatState& other, double d,
                             Encounter type, const Repulsion& repulsion) {
    const FieldParams& p = repulsion.params();
    const double strength = repulsion_strength(d, p);
    if (strength <= 0.0) {
        return Eigen::Vector2d::Zero();
    }
    const Eigen::Vector2d away = (self.position - other.position) / d;
    switch (type) {
    case Encounter::Clear:
        return Eigen::Vector2d::Zero(); // no risk: nobody gives way (run.cpp keeps r_crit safe)
    case Encounter::HeadOn: {
        return strength * repulsion.to_starboard(away);
    }
    case Encounter::Crossing: {
        // Away from where the other will be at the closest approach: this boat slows and turns
        // behind it.
        const Eigen::Vector2d dp = self.position - other.position;
        const Eigen::Vector2d dv = self.velocity - other.velocity;
        const double dv2 = dv.squaredNorm();
        const double t = dv2 > 1e-9 ? std::clamp(-dp.dot(dv) / dv2, 0.0, kCrossingLookahead) : 0.0;
        const Eigen::Vector2d from = self.position - (other.position + t * other.velocity);
        const double n = from.norm();
        return strength * (n > 1e-6 ? Eigen::Vector2d(from / n) : away);
    }
    case Encounter::Overtaking: {
        // Off the other's track, to the side this boat is on (its own starboard when dead astern).
        const Eigen::Vector2d& bow = other.bow;
        Eigen::Vector2d side = away - away.dot(bow) * bow;
        if (side.norm() < 0.2) {
            side = Eigen::Vector2d(self.bow.y(), -self.bow.x());
        }
        return strength * side.normalized();
    }
    }
    return strength * away;
}

} // namespace culture::sim
