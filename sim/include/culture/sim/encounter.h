#pragma once
// The rules of the road where the culture is silent. The culture decides who gives way (the
// dialogue's loser, run.h); the encounter decides how, after the COLREGs sectors (rules 13-15):
//   overtaking  one vessel comes up on the other from more than 22.5 degrees abaft its beam, on a
//               course within 67.5 degrees of the other's: the overtaker keeps clear (rule 13
//               holds "notwithstanding" the others, so under the colregs rules the overtaker gives
//               way whatever the dialogue said), moving aside off the other's track;
//   head-on     reciprocal courses within 6 degrees, each ahead of the other's beam: both turn to
//               starboard (the loser from its activation radius, the winner inside r_crit);
//   crossing    otherwise: the give-way vessel (COLREGs: the one that has the other on its
//               starboard side; here: whichever the dialogue made give way) passes astern, repelled
//               from where the other will be at their closest approach.
//   clear       no risk of collision (rule 7): the range is not decreasing (by at least
//               kMinClosingSpeed), or the closest point of approach on the present courses and
//               speeds is farther than the limit given (run.cpp: field.risk_distance, 200 m).
//               Same-course neighbours abeam, or a follower no faster than the vessel ahead, are
//               clear: no one is stand-on or give-way. Under the colregs rules a clear pair gets no
//               give-way push; inside r_crit both vessels get the paper's safety repulsion
//               (field.h), as the dialogue's winner does in every encounter.
// Overtaking needs the overtaker faster along the other's track. A pair is classified from the
// step it first comes within r_max (its dialogue), and again every step while it is clear and
// within r_max; its first encounter other than clear is kept. The summary reports pairs per
// type, "clear" for those that never became an encounter. Under the scenario's "paper" rules
// every pair is steered by the paper's field (field.h) and the encounter is only reported.

#include "culture/sim/boat.h"
#include "culture/sim/field.h"
#include "culture/sim/params.h"
#include "culture/sim/scenario.h"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <numbers>
#include <string_view>

namespace culture::sim {

enum class Encounter : std::uint8_t { HeadOn, Crossing, Overtaking, Clear };
inline constexpr std::array<Encounter, 4> kEncounters{Encounter::HeadOn, Encounter::Crossing,
                                                      Encounter::Overtaking, Encounter::Clear};
std::string_view encounter_name(Encounter type); // "head-on", "crossing", "overtaking", "clear"
// Crossing and overtaking: one vessel stands on, the other gives way.
inline constexpr bool has_stand_on(Encounter type) {
    return type == Encounter::Crossing || type == Encounter::Overtaking;
}

// The COLREGs sectors.
inline constexpr double kAbaftBeam = std::numbers::pi * 112.5 / 180.0;     // overtaking: bearing
                                                                           // beyond this from bow
inline constexpr double kHeadOnTolerance = std::numbers::pi * 6.0 / 180.0; // from reciprocal
// m/s: a range decreasing more slowly is not closing (1000 m take over half an hour).
inline constexpr double kMinClosingSpeed = 0.5;
// How far ahead a crossing give-way vessel looks for the other's closest approach.
inline constexpr double kCrossingLookahead = 60.0; // s

struct EncounterClass {
    Encounter type = Encounter::Crossing;
    // Who keeps clear by COLREGs: 0 vessel a, 1 vessel b, 2 both (head-on), 3 nobody (clear).
    // Overtaking: the overtaker; crossing: the vessel that has the other further on its
    // starboard side.
    std::uint8_t give_way = 0;
};
inline constexpr std::uint8_t kBothGiveWay = 2;
inline constexpr std::uint8_t kNobodyGivesWay = 3;

// Whether a and b are at risk of collision: closing by at least kMinClosingSpeed, with their
// closest point of approach (present velocities) within cpa_limit (m). No trigonometry: run.cpp
// asks it every step of a clear pair within r_max.
bool at_risk(const BoatState& a, const BoatState& b, double cpa_limit);
// The same from b's position and velocity relative to a's (b - a).
bool at_risk(const Eigen::Vector2d& dp, const Eigen::Vector2d& dv, double cpa_limit);

// The encounter of vessel a and vessel b from their positions (m), bows and velocities (m/s):
// clear unless at_risk, else by the COLREGs sectors (above).
EncounterClass classify_encounter(const BoatState& a, const BoatState& b, double cpa_limit);

// The bearing of `other` from `self`, relative to self's heading, in [-pi, pi): > 0 to port,
// < 0 to starboard.
double relative_bearing(const Eigen::Vector2d& self, double heading, const Eigen::Vector2d& other);

// The push that makes `self` give way to `other` at distance d (> 0) in an encounter of `type`
// under `rules`: the paper's repulsion (field.h) under the paper's rules; under colregs the
// repulsion's strength, directed by the encounter (see above), and none for a clear pair.
// The colregs push (encounter.cpp).
Eigen::Vector2d colregs_push(const BoatState& self, const BoatState& other, double distance,
                             Encounter type, const Repulsion& repulsion);
// Inline, so that the paper's rules cost the step nothing over calling the repulsion directly.
inline Eigen::Vector2d give_way_push(const BoatState& self, const BoatState& other, double distance,
                                     Encounter type, RoadRules rules, const Repulsion& repulsion) {
    return rules == RoadRules::Paper ? repulsion(self, other, distance)
                                     : colregs_push(self, other, distance, type, repulsion);
}

} // namespace culture::sim
