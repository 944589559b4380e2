// The paper's Example 1 (examples/seat.culture), expanded by hand.
#include "culture/model/culture.h"
#include "helpers.h"

#include <doctest/doctest.h>
#include <set>

using namespace culture;

TEST_CASE("seat: the alteroceptive expansion matches the one worked out by hand") {
    const auto out =
        compiler::compile_file(CULTURE_EXAMPLES_DIR "/seat.culture", test::test_options());
    INFO(out.render());
    REQUIRE(out.ok());
    const model::Culture& c = *out.culture;

    // Base culture: Seat (motion), Older, WorseHealth; Older->Seat, WorseHealth->{Seat, Older}.
    REQUIRE(c.arguments.size() == 3);
    CHECK(c.arguments[0].motion);
    CHECK(c.attacks == std::vector<model::Attack>{{1, 0}, {2, 0}, {2, 1}});

    // Canonical order: motion [H.pro, H.opp], then [H.pro, H.opp, F.pro, F.opp] per argument.
    const std::vector<std::string> names = {
        "Seat.H.pro",        "Seat.H.opp",       "Older.H.pro",       "Older.H.opp",
        "Older.F.pro",       "Older.F.opp",      "WorseHealth.H.pro", "WorseHealth.H.opp",
        "WorseHealth.F.pro", "WorseHealth.F.opp"};
    REQUIRE(c.nodes.size() == 10);
    for (model::NodeId id = 0; id < 10; ++id) {
        CHECK(c.node_name(id) == names[id]);
    }

    // Rules 1-3 inside Older and WorseHealth (6 each), rule 4 for the three base attacks:
    // onto a motion 2 each, onto an argument 4 each: 12 + 2 + 2 + 4 = 20.
    const std::set<std::pair<std::string, std::string>> expected = {
        // Older: hypotheses and facts attack each other, facts attack the adversary hypothesis.
        {"Older.H.pro", "Older.H.opp"},
        {"Older.H.opp", "Older.H.pro"},
        {"Older.F.pro", "Older.F.opp"},
        {"Older.F.opp", "Older.F.pro"},
        {"Older.F.pro", "Older.H.opp"},
        {"Older.F.opp", "Older.H.pro"},
        // WorseHealth: the same six.
        {"WorseHealth.H.pro", "WorseHealth.H.opp"},
        {"WorseHealth.H.opp", "WorseHealth.H.pro"},
        {"WorseHealth.F.pro", "WorseHealth.F.opp"},
        {"WorseHealth.F.opp", "WorseHealth.F.pro"},
        {"WorseHealth.F.pro", "WorseHealth.H.opp"},
        {"WorseHealth.F.opp", "WorseHealth.H.pro"},
        // Older -> Seat: the hypotheses attack the adversary's motion.
        {"Older.H.pro", "Seat.H.opp"},
        {"Older.H.opp", "Seat.H.pro"},
        // WorseHealth -> Seat.
        {"WorseHealth.H.pro", "Seat.H.opp"},
        {"WorseHealth.H.opp", "Seat.H.pro"},
        // WorseHealth -> Older: onto the adversary's hypothesis and verified fact.
        {"WorseHealth.H.pro", "Older.H.opp"},
        {"WorseHealth.H.pro", "Older.F.opp"},
        {"WorseHealth.H.opp", "Older.H.pro"},
        {"WorseHealth.H.opp", "Older.F.pro"},
    };
    std::set<std::pair<std::string, std::string>> actual;
    for (const model::Attack& a : c.node_attacks) {
        actual.insert({c.node_name(a.attacker), c.node_name(a.target)});
    }
    CHECK(c.node_attacks.size() == 20);
    CHECK(actual == expected);
}

TEST_CASE("seat: costs, sentences, disclosure, agents and population") {
    const auto out =
        compiler::compile_file(CULTURE_EXAMPLES_DIR "/seat.culture", test::test_options());
    REQUIRE(out.ok());
    const model::Culture& c = *out.culture;
    CHECK(c.name == "seat");
    CHECK(c.arguments[1].sentence == "I am older than you.");
    CHECK(c.arguments[1].hypothesis_cost == 2);
    CHECK(c.arguments[1].fact_cost == 2);
    CHECK(c.arguments[2].hypothesis_cost == 3);
    // Older reads age (feature 0); WorseHealth's hypothesis and fact both read health (1).
    CHECK(c.arguments[1].fact_discloses == std::vector<model::FeatureId>{0});
    CHECK(c.arguments[1].hypothesis_discloses == std::vector<model::FeatureId>{0});
    CHECK(c.arguments[2].hypothesis_discloses == std::vector<model::FeatureId>{1});
    CHECK(c.features[1].values ==
          std::vector<std::string>{"healthy", "minor", "chronic", "serious"});
    REQUIRE(c.agents.size() == 2);
    CHECK(c.agents[0].name == "belle");
    CHECK(c.agents[0].values == std::vector<model::Value>{60, 1});
    CHECK(c.agents[1].values == std::vector<model::Value>{45, 3});
    CHECK(c.population.declared);
    CHECK(c.population.features[0].kind == model::Distribution::Kind::Uniform);
    CHECK(c.population.features[0].low == 18);
    CHECK(c.population.features[0].high == 95);
    CHECK(c.population.features[1].weights == std::vector<double>{6, 3, 2, 1});
    CHECK(out.warning_count() == 0);
}

TEST_CASE("boat: the paper's table gives 14 arguments, 73 attacks, 54 nodes") {
    const auto out =
        compiler::compile_file(CULTURE_EXAMPLES_DIR "/boat.culture", test::test_options());
    INFO(out.render());
    REQUIRE(out.ok());
    CHECK(out.culture->arguments.size() == 14);
    CHECK(out.culture->attacks.size() == 73);
    CHECK(out.culture->nodes.size() == 54);
}
