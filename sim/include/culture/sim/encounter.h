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
// A pair's encounter is classified once, when the pair first comes within r_max (its dialogue),
// and kept: the summary reports per encounter type. Under the scenario's "paper" rules every
// pair is steered by the paper's field (field.h) and the encounter is only reported.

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

enum class Encounter : std::uint8_t { HeadOn, Crossing, Overtaking };
inline constexpr std::array<Encounter, 3> kEncounters{Encounter::HeadOn, Encounter::Crossing,
                                                      Encounter::Overtaking};
std::string_view encounter_name(Encounter type); // "head-on", "crossing", "overtaking"

// The COLREGs sectors.
inline constexpr double kAbaftBeam = std::numbers::pi * 112.5 / 180.0;     // overtaking: bearing
                                                                           // beyond this from bow
inline constexpr double kHeadOnTolerance = std::numbers::pi * 6.0 / 180.0; // from reciprocal
// How far ahead a crossing give-way vessel looks for the other's closest approach.
inline constexpr double kCrossingLookahead = 60.0; // s

struct EncounterClass {
    Encounter type = Encounter::Crossing;
    // Who keeps clear by COLREGs: 0 vessel a, 1 vessel b, 2 both (head-on). Overtaking: the
    // overtaker; crossing: the vessel that has the other further on its starboard side.
    std::uint8_t give_way = 0;
};
inline constexpr std::uint8_t kBothGiveWay = 2;

// The encounter of vessel a and vessel b from their positions (m) and headings (rad,
// counter-clockwise from east).
EncounterClass classify_encounter(const Eigen::Vector2d& position_a, double heading_a,
                                  const Eigen::Vector2d& position_b, double heading_b);

// The bearing of `other` from `self`, relative to self's heading, in [-pi, pi): > 0 to port,
// < 0 to starboard.
double relative_bearing(const Eigen::Vector2d& self, double heading, const Eigen::Vector2d& other);

// The push that makes `self` give way to `other` at distance d (> 0) in an encounter of `type`
// under `rules`: the paper's repulsion (field.h) under the paper's rules; under colregs the
// repulsion's strength, directed by the encounter (see above).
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
