// The phrasing rules of explanations, one table row per sentence: the hypothesis rewrite
// (explain/src/hypothesis.cpp) must be right where it rewrites, and fall back to the neutral
// "Perhaps ..." everywhere else; names, labels, units and plurals read as English.

#include "culture/explain/explain.h"
#include "test_cultures.h"

#include <doctest/doctest.h>

using namespace culture;

namespace {

struct Row {
    const char* sentence;
    const char* hypothesis;
};

// Sentences written by authors of several domains (seats, boats, exam halls, intersections,
// intensive care, freight), with the hypothesis a careful writer would derive.
constexpr Row kRows[] = {
    // "I" + auxiliary.
    {"I am older than you.", "I may be older than you"},
    {"I'm older than you.", "I may be older than you"},
    {"I am not in a hurry.", "I may not be in a hurry"},
    {"I'm not carrying passengers.", "I may not be carrying passengers"},
    {"I have a more serious health condition.", "I may have a more serious health condition"},
    {"I've waited longer.", "I may have waited longer"},
    {"I have waited longer than you.", "I may have waited longer than you"},
    {"I was here first.", "I may have been here first"},
    {"I will miss my connection.", "I may miss my connection"},
    {"I can prove my booking.", "I may be able to prove my booking"},
    {"I cannot take the stairs.", "I may not be able to take the stairs"},
    {"I must leave before noon.", "I may have to leave before noon"},
    {"I had the slot before you.", "I may have had the slot before you"},
    // "I" + a verb whose tense is clear.
    {"I booked the hall earlier.", "I may have booked the hall earlier"},
    {"I arrived at the junction first.", "I may have arrived at the junction first"},
    {"I went through the lock yesterday.", "I may have gone through the lock yesterday"},
    {"I took the exam last year.", "I may have taken the exam last year"},
    {"I paid for the berth.", "I may have paid for the berth"},
    {"I carry a VIP.", "I may carry a VIP"},
    {"I need the accessible seating.", "I may need the accessible seating"},
    {"I exceed the speed limit.", "I may exceed the speed limit"},
    {"I always arrive first.", "I may always arrive first"},
    {"I already booked the hall.", "I may already have booked the hall"},
    {"I usually travel alone.", "I may usually travel alone"},
    // A short subject + auxiliary.
    {"My vessel is older than yours.", "My vessel may be older than yours"},
    {"My cohort's results are below target.", "My cohort's results may be below target"},
    {"My patient was referred before yours.", "My patient may have been referred before yours"},
    {"My car is not a taxi.", "My car may not be a taxi"},
    {"My students have no other room.", "My students may have no other room"},
    {"My students can't use the stairs.", "My students may not be able to use the stairs"},
    {"There is a child on board.", "There may be a child on board"},
    {"There are more passengers in my bus.", "There may be more passengers in my bus"},
    {"It is my turn.", "It may be my turn"},
    {"Our exam has more candidates.", "Our exam may have more candidates"},
    {"The ambulance must pass first.", "The ambulance may have to pass first"},
    {"My car parts are cheaper.", "My car parts may be cheaper"},
    // Determiner + singular noun + a verb in the third person.
    {"My commanding officer outranks yours.", "My commanding officer may outrank yours"},
    {"My vessel belongs to a higher service category than yours.",
     "My vessel may belong to a higher service category than yours"},
    {"My bus carries more passengers.", "My bus may carry more passengers"},
    {"My cargo reaches port sooner.", "My cargo may reach port sooner"},
    {"My lane goes straight on.", "My lane may go straight on"},
    // Already hedged: left alone.
    {"I may be older than you.", "I may be older than you"},
    {"My claim might hold.", "My claim might hold"},
    // Everything else: the neutral form, never a broken rewrite.
    {"More of my students need the hall's accessible seating.",
     "Perhaps more of my students need the hall's accessible seating"},
    {"My cohort's results fell further below target.",
     "Perhaps my cohort's results fell further below target"},
    {"The hall I booked is next to the other one.",
     "Perhaps the hall I booked is next to the other one"},
    {"My exam needs the hall that is next to the library.",
     "My exam may need the hall that is next to the library"},
    {"Older vessel.", "Perhaps older vessel"},
    {"Intensive care adds ten points to my patient's survival.",
     "Perhaps intensive care adds ten points to my patient's survival"},
    {"Seniority matters more than speed.", "Perhaps seniority matters more than speed"},
    {"ICU beds go to the sickest.", "Perhaps ICU beds go to the sickest"},
    {"I alone hold the key.", "Perhaps I alone hold the key"},
    {"I'd lose my slot.", "Perhaps I'd lose my slot"},
    {"Emergency vehicles go first, and mine is one.",
     "Perhaps emergency vehicles go first, and mine is one"},
    // Two clauses: "may" would hedge only the first and leave the second a claim (about the
    // adversary, often), so the whole sentence is hedged, a semicolon read as "and".
    {"I carry medical supplies and you do not.", "Perhaps I carry medical supplies and you do not"},
    {"I am older but you are sicker.", "Perhaps I am older but you are sicker"},
    {"My patient will die within hours without the bed; yours can safely wait.",
     "Perhaps my patient will die within hours without the bed and yours can safely wait"},
    {"My delivery is a STAT order; yours is not.",
     "Perhaps my delivery is a STAT order and yours is not"},
    {"Your exam is only a mock; mine counts.", "Perhaps your exam is only a mock and mine counts"},
    {"My exam counts; but yours is a mock.", "Perhaps my exam counts but yours is a mock"},
    {"I booked earlier, so the hall is mine.", "Perhaps I booked earlier, so the hall is mine"},
    {"I need the seat because I am ill.", "Perhaps I need the seat because I am ill"},
    {"I am 65 or older.", "Perhaps I am 65 or older"},
    {"My battery is critically low: a detour could strand me.",
     "Perhaps my battery is critically low: a detour could strand me"},
    {"", "Perhaps so"},
};

} // namespace

TEST_CASE("hypotheses: rewritten only where certain, else the neutral form") {
    for (const Row& row : kRows) {
        CAPTURE(row.sentence);
        CHECK(explain::as_hypothesis(row.sentence) == row.hypothesis);
    }
}

TEST_CASE("an author's hypothesis sentence wins over the rewrite") {
    model::Argument a;
    a.sentence = "I booked the hall earlier.";
    CHECK(explain::hypothesis_sentence(a) == "I may have booked the hall earlier");
    a.hypothesis_sentence = "My booking may be older than yours.";
    CHECK(explain::hypothesis_sentence(a) == "My booking may be older than yours");
}

TEST_CASE("names as phrases") {
    struct NameRow {
        const char* name;
        const char* phrase;
    };
    constexpr NameRow rows[] = {
        {"WorseHealth", "worse health"}, {"vip_on_board", "vip on board"},
        {"wait_ds", "wait ds"},          {"sirenOn", "siren on"},
        {"ICUBed", "ICU bed"},           {"MorePassengers", "more passengers"},
        {"left_turn", "left turn"},      {"x", "x"},
    };
    for (const NameRow& row : rows) {
        CAPTURE(row.name);
        CHECK(explain::argument_phrase(row.name) == row.phrase);
    }
    CHECK(explain::display_name("belle") == "Belle");
    CHECK(explain::display_name("City_bus") == "City bus");
    CHECK(explain::display_name("robotaxi") == "Robotaxi");
    model::Agent bus;
    bus.name = "city_bus";
    CHECK(explain::display_name(bus) == "City bus");
    bus.display_name = "The number 12 bus";
    CHECK(explain::display_name(bus) == "The number 12 bus");
}

TEST_CASE("disclosures: labels and units where given, the neutral form otherwise") {
    model::Culture c = test::seat_culture();
    const model::FeatureId age = *c.find_feature("age");
    const model::FeatureId health = *c.find_feature("health");
    // No label: a one-word singular name reads "my NAME is VALUE", others the neutral form.
    CHECK(explain::disclosure_phrase(c, age, 60) == "my age is 60");
    CHECK(explain::disclosure_phrase(c, health, 1) == "my health is minor");
    c.features[health].name = "passengers";
    CHECK(explain::disclosure_phrase(c, health, 1) == "passengers: minor");
    c.features[health].name = "wait_ds";
    CHECK(explain::disclosure_phrase(c, health, 1) == "wait ds: minor");
    // A label reads as a noun phrase, the unit agrees with the number.
    c.features[age].label = "age";
    c.features[age].unit = "year";
    c.features[age].unit_plural = "years";
    CHECK(explain::disclosure_phrase(c, age, 60) == "my age is 60 years");
    CHECK(explain::disclosure_phrase(c, age, 1) == "my age is 1 year");
    CHECK(explain::value_phrase(c, age, 0) == "0 years");
    // A bool reads yes/no, with or without a label.
    model::Feature siren;
    siren.name = "siren_on";
    siren.kind = model::FeatureKind::Bool;
    siren.values = {"false", "true"};
    siren.max = 1;
    c.features.push_back(siren);
    const auto s = static_cast<model::FeatureId>(c.features.size() - 1);
    // A name of the shape NOUN_on reads as a sentence, whatever its label.
    CHECK(explain::disclosure_phrase(c, s, 1) == "my siren is on");
    CHECK(explain::disclosure_phrase(c, s, 0) == "my siren is off");
    c.features[s].name = "lights_on"; // a plural noun: not certain, the neutral form
    CHECK(explain::disclosure_phrase(c, s, 1) == "lights on: yes");
    c.features[s].name = "can_hover";
    CHECK(explain::disclosure_phrase(c, s, 1) == "I can hover");
    CHECK(explain::disclosure_phrase(c, s, 0) == "I cannot hover");
    c.features[s].name = "emergency";
    c.features[s].label = "emergency flag";
    CHECK(explain::disclosure_phrase(c, s, 0) == "emergency flag: no");
    CHECK(explain::feature_label(c.features[s]) == "emergency flag");
    // The author's phrase wins, inside the move's sentence: no full stop, "My" lower-cased.
    c.features[s].phrase_true = "I have an emergency flag.";
    c.features[s].phrase_false = "My flag is down.";
    CHECK(explain::disclosure_phrase(c, s, 1) == "I have an emergency flag");
    CHECK(explain::disclosure_phrase(c, s, 0) == "my flag is down");
}

TEST_CASE("enum disclosures read as sentences where the name is a noun phrase") {
    model::Culture c = test::seat_culture();
    const model::FeatureId health = *c.find_feature("health");
    c.features[health].name = "payload_class";
    CHECK(explain::disclosure_phrase(c, health, 3) == "my payload class is serious");
    c.features[health].name = "altitude_band";
    CHECK(explain::disclosure_phrase(c, health, 0) == "my altitude band is healthy");
    c.features[health].name = "wait_ds"; // a word too short to be sure of
    CHECK(explain::disclosure_phrase(c, health, 0) == "wait ds: healthy");
    c.features[health].name = "accessible_needs"; // a plural
    CHECK(explain::disclosure_phrase(c, health, 0) == "accessible needs: healthy");
    // An int's words are as often a measure as a noun: "minutes late" stays neutral.
    const model::FeatureId age = *c.find_feature("age");
    c.features[age].name = "minutes_late";
    CHECK(explain::disclosure_phrase(c, age, 12) == "minutes late: 12");
}

TEST_CASE("counts agree with their nouns") {
    CHECK(explain::count_phrase(0, "move", "moves") == "0 moves");
    CHECK(explain::count_phrase(1, "move", "moves") == "1 move");
    CHECK(explain::count_phrase(2, "warning", "warnings") == "2 warnings");
}
