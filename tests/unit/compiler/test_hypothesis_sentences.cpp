// The hypothesis sentences explanations derive from the example cultures' sentences
// (explain::as_hypothesis), pinned one by one: grammar/README.md promises that a derived
// sentence never changes what the argument means, so each was read and judged by hand. A
// rewrite ("I may ...") keeps every word of the sentence; anything it cannot rewrite safely
// (two clauses, an unusual subject) is hedged whole ("Perhaps ..."). A new example argument
// without its own `hypothesis "..."` sentence fails here until its derived sentence is read and
// added.
#include "culture/explain/explain.h"
#include "helpers.h"

#include <doctest/doctest.h>
#include <map>

using namespace culture;

namespace {

// culture/argument -> the derived hypothesis sentence.
const std::map<std::string, std::string> kDerived = {
    {"boat/DiplomaticCredentials", "I may carry higher diplomatic credentials than you"},
    {"boat/EmergencyNature", "I may have a more serious emergency on board than you"},
    {"boat/HigherCategory", "My vessel may belong to a higher service category than yours"},
    {"boat/MilitaryRank", "My commanding officer may outrank yours"},
    {"boat/PayloadType", "My cargo may be more vital than yours"},
    {"boat/SensitivePayload", "My cargo may be more sensitive than yours"},
    {"boat/SuperVIPOnBoard", "I may carry a more senior head of government than you"},
    {"boat/TaskNature", "My task may be more important than yours"},
    {"boat/TaskedStatus", "My vessel may be on more pressing duty than yours"},
    {"boat/UndercoverOps", "I may be on an undercover operation"},
    {"boat/VIPOnBoard", "I may carry a more important passenger than you"},
    {"boat/VehicleAge", "My vessel may be older than yours"},
    {"boat/VehicleCost", "My vessel may be more expensive than yours"},
    {"boat_uniform/DiplomaticCredentials", "I may carry higher diplomatic credentials than you"},
    {"boat_uniform/EmergencyNature", "I may have a more serious emergency on board than you"},
    {"boat_uniform/HigherCategory", "My vessel may belong to a higher service category than yours"},
    {"boat_uniform/MilitaryRank", "My commanding officer may outrank yours"},
    {"boat_uniform/PayloadType", "My cargo may be more vital than yours"},
    {"boat_uniform/SensitivePayload", "My cargo may be more sensitive than yours"},
    {"boat_uniform/SuperVIPOnBoard", "I may carry a more senior head of government than you"},
    {"boat_uniform/TaskNature", "My task may be more important than yours"},
    {"boat_uniform/TaskedStatus", "My vessel may be on more pressing duty than yours"},
    {"boat_uniform/UndercoverOps", "I may be on an undercover operation"},
    {"boat_uniform/VIPOnBoard", "I may carry a more important passenger than you"},
    {"boat_uniform/VehicleAge", "My vessel may be older than yours"},
    {"boat_uniform/VehicleCost", "My vessel may be more expensive than yours"},
    {"corridor/ColdChain", "Perhaps my cargo must stay cold and its cooling time is running out"},
    {"corridor/LowBattery",
     "Perhaps my battery is critically low: a detour could strand me in the corridor"},
    {"corridor/MoreReversing", "Perhaps backing me up means more reversing than backing you up"},
    {"corridor/PatientOnBoard", "I may be carrying a patient"},
    {"corridor/RunningLate", "I may be at least ten minutes further behind schedule than you"},
    {"corridor/StatOrder", "Perhaps my delivery is a STAT order and yours is not"},
    {"corridor/UrgentCargo", "My cargo may be more urgent than yours"},
    {"drones/EmergencyLanding", "I may be making an emergency landing"},
    {"drones/HigherPriority", "My mission may have a higher priority than yours"},
    {"exam_hall/AccessibleSeating",
     "Perhaps more of my students need the hall's accessible seating"},
    {"exam_hall/BelowTarget", "Perhaps my cohort's results fell further below target"},
    {"exam_hall/BookedEarlier", "I may have booked the hall earlier"},
    {"exam_hall/LargerCohort", "My cohort may be larger than yours"},
    {"exam_hall/Resit", "My exam may be a resit that cannot move to another day"},
    {"four_way_stop/ArrivedFirst", "I may have waited longer at the stop line"},
    {"four_way_stop/Emergency", "I may be an emergency vehicle on a call"},
    {"four_way_stop/StraightOn", "Perhaps I am going straight on and you are turning"},
    {"icu_triage/BetterPrognosis",
     "Perhaps my patient's triage priority score (organ failure, comorbidities) is better"},
    {"icu_triage/FrontlineWorker",
     "Perhaps my patient is a frontline health-care worker and yours is not"},
    {"icu_triage/GreaterBenefit",
     "Perhaps intensive care adds at least ten points more to my patient's survival than to yours"},
    {"icu_triage/LessFrail",
     "Perhaps my patient is markedly less frail than yours (two or more points)"},
    {"icu_triage/ReferredFirst", "My patient may have been referred before yours"},
    {"icu_triage/TimeCritical",
     "Perhaps my patient will die within hours without the bed and yours can safely wait"},
    {"icu_triage/Younger", "My patient may be in a younger life-cycle band than yours"},
    {"seat/Older", "I may be older than you"},
    {"seat/WorseHealth", "I may have a more serious health condition"},
};

} // namespace

TEST_CASE("derived hypothesis sentences of the example cultures keep their meaning") {
    std::map<std::string, std::string> derived;
    for (const char* path :
         {CULTURE_EXAMPLES_DIR "/seat.culture", CULTURE_EXAMPLES_DIR "/boat.culture",
          CULTURE_EXAMPLES_DIR "/corridor.culture", CULTURE_EXAMPLES_DIR "/exam_hall.culture",
          CULTURE_EXAMPLES_DIR "/four_way_stop.culture", CULTURE_EXAMPLES_DIR "/icu_triage.culture",
          CULTURE_EXAMPLES_DIR "/drones.culture",
          CULTURE_SIM_CULTURES_DIR "/boat_uniform.culture"}) {
        CAPTURE(path);
        const auto out = compiler::compile_file(path, test::test_options());
        REQUIRE(out.culture);
        for (const model::Argument& a : out.culture->arguments) {
            if (!a.motion && a.hypothesis_sentence.empty()) {
                derived[out.culture->name + "/" + a.name] = explain::as_hypothesis(a.sentence);
            }
        }
    }
    for (const auto& [name, sentence] : derived) {
        CAPTURE(name);
        const auto pinned = kDerived.find(name);
        if (pinned == kDerived.end()) {
            FAIL_CHECK("not pinned: {\"" << name << "\", \"" << sentence << "\"},");
            continue;
        }
        CHECK(sentence == pinned->second);
    }
    CHECK(derived.size() == kDerived.size());
}
