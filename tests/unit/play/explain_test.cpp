#include "culture/dialogue/dialogue.h"
#include "culture/explain/explain.h"
#include "culture/explain/json.h"
#include "culture/explain/of_dialogue.h"
#include "test_cultures.h"

#include <doctest/doctest.h>

using namespace culture;

namespace {

// Plays seat between two of its agents with fixed moves after the opening.
explain::Transcript seat_dialogue(const model::Culture& c, std::size_t pro, std::size_t opp,
                                  std::int32_t budget, std::vector<std::string> moves) {
    dialogue::DialogueTables tables(c);
    auto strategy = dialogue::make_strategy("defensive", tables);
    dialogue::Dialogue d(tables, dialogue::make_player(c.agents[pro], budget, strategy.get()),
                         dialogue::make_player(c.agents[opp], budget, strategy.get()));
    for (const std::string& m : moves) {
        REQUIRE(!d.play(*c.find_node(m)));
    }
    d.run();
    return explain::transcript_of(d, explain::explain_player(c.agents[pro], budget, "defensive"),
                                  explain::explain_player(c.agents[opp], budget, "defensive"));
}

} // namespace

TEST_CASE("the paper's Example 1: Belle raises age, Cadence answers with health") {
    const model::Culture c = test::seat_culture();
    // Cadence (agents[1]) proposes; Belle (agents[0]) answers with age, Cadence with health.
    const explain::Transcript t = seat_dialogue(c, 1, 0, 10, {"Older.H.opp", "WorseHealth.H.pro"});
    CHECK(explain::explain(c, t) ==
          "Cadence: I think I should have this seat.\n"
          "Belle: I may be older than you; my age is 60. (age disclosed, cost 2, Belle has spent "
          "2/10)\n"
          "Cadence: I may have a more serious health condition; my health is serious. (health "
          "disclosed, cost 3, Cadence has spent 3/10)\n"
          "Belle is convinced: they have nothing left to answer \"worse health\".\n"
          "Outcome: Cadence (proponent) wins, Belle was convinced after 3 moves.\n"
          "Objective outcome (full information): Cadence should win; the dialogue agrees.\n");
}

TEST_CASE("a concession names what the loser could not afford") {
    const model::Culture c = test::seat_culture();
    const explain::Transcript t = seat_dialogue(c, 1, 0, 2, {"Older.H.opp"});
    REQUIRE(t.end == explain::End::Conceded);
    CHECK(t.unaffordable == std::vector<model::NodeId>{*c.find_node("WorseHealth.H.pro")});
    const std::string text = explain::explain(c, t);
    CHECK(text.find("Cadence concedes: they could still argue \"worse health\" (cost 3) but it "
                    "would exceed their privacy budget of 2, 0 spent (agree to disagree).\n") !=
          std::string::npos);
    CHECK(text.find("the dialogue disagrees, unfair to Cadence") != std::string::npos);
    // No gendered pronouns.
    for (const char* pronoun : {" she ", " her ", " he ", " his "}) {
        CHECK(text.find(pronoun) == std::string::npos);
    }
}

TEST_CASE("a verified fact reads as the sentence plus 'verified'") {
    model::Culture c = test::seat_culture();
    c.agents.push_back({"elder", {70, 3}, {}, {}, {}});
    const explain::Transcript t = seat_dialogue(c, 2, 0, 10, {"Older.H.opp", "Older.F.pro"});
    const std::string text = explain::explain(c, t);
    CHECK(text.find("Elder: I am older than you, verified: my age is 70. (age disclosed, cost 2, "
                    "Elder has spent 2/10)") != std::string::npos);
}

TEST_CASE("JSON uses canonical names and the documented fields") {
    const model::Culture c = test::seat_culture();
    const explain::Transcript t = seat_dialogue(c, 1, 0, 2, {"Older.H.opp"});
    const auto j = explain::to_json(c, t);
    CHECK(j["winner"] == "opp");
    CHECK(j["end"] == "conceded");
    REQUIRE(j["moves"].size() == 2);
    CHECK(j["moves"][0]["player"] == "pro");
    CHECK(j["moves"][0]["arg"] == "Seat.H.pro");
    CHECK(j["moves"][1]["arg"] == "Older.H.opp");
    CHECK(j["moves"][1]["cost"] == 2);
    CHECK(j["spent"]["pro"] == 0);
    CHECK(j["spent"]["opp"] == 2);
    CHECK(j["objective"] == "pro");
    CHECK(j["fair"] == false);
    // The documented fields come first, in the documented order.
    auto it = j.begin();
    for (const char* key : {"winner", "end", "moves", "spent", "objective"}) {
        CHECK(it.key() == key);
        ++it;
    }
}

TEST_CASE("an unlimited budget prints no denominator") {
    const model::Culture c = test::seat_culture();
    const explain::Transcript t =
        seat_dialogue(c, 1, 0, dialogue::kUnlimitedBudget, {"Older.H.opp"});
    CHECK(explain::explain(c, t).find("Belle has spent 2)") != std::string::npos);
}

TEST_CASE("per-feature accounting: a move costs the features it newly discloses") {
    model::Culture c = test::seat_culture();
    c.accounting = model::Accounting::PerFeature;
    c.features[0].cost = 5; // age
    const explain::Transcript t = seat_dialogue(c, 1, 0, 4, {});
    // Belle cannot afford her age (5 > 4) but can afford health (3): defensive picks it anyway.
    const std::string text = explain::explain(c, t);
    CHECK(text.find("Belle: I may have a more serious health condition; my health is minor. "
                    "(health disclosed, cost 3, Belle has spent 3/4)") != std::string::npos);
}
