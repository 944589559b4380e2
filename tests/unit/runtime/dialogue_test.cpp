#include "culture/dialogue/dialogue.h"
#include "culture/dialogue/player.h"
#include "test_cultures.h"

#include <doctest/doctest.h>

using namespace culture;
using namespace culture::dialogue;
using model::Role;

namespace {

Player agent(std::string name, model::Value age, model::Value health, std::int32_t budget,
             const Strategy* strategy = nullptr) {
    return Player{std::move(name), {age, health}, budget, strategy};
}

std::vector<std::string> names(const model::Culture& c, const std::vector<NodeId>& nodes) {
    std::vector<std::string> out;
    for (NodeId n : nodes) {
        out.push_back(c.node_name(n));
    }
    return out;
}

std::vector<std::string> path(const model::Culture& c, const Outcome& o) {
    std::vector<std::string> out;
    for (const MoveRecord& m : o.moves) {
        out.push_back(c.node_name(m.node));
    }
    return out;
}

} // namespace

TEST_CASE("Example 1: Belle raises age, Cadence answers with the fact or switches to health") {
    model::Culture c = test::seat_culture();
    DialogueTables tables(c);
    // Cadence (pro, 70, serious) claims the seat; Belle (opp, 60, minor) answers.
    Dialogue d(tables, agent("cadence", 70, 3, kUnlimitedBudget),
               agent("belle", 60, 1, kUnlimitedBudget));
    REQUIRE(d.moves().size() == 1);
    CHECK(c.node_name(d.moves()[0].node) == "Seat.H.pro");
    CHECK(d.to_move() == Role::Opp);
    CHECK(names(c, d.legal_moves()) ==
          std::vector<std::string>{"Older.H.opp", "WorseHealth.H.opp"});
    // Before Belle speaks, Cadence knows nothing of her.
    CHECK(d.knowledge(Role::Pro).known_count() == 0);

    REQUIRE_FALSE(d.play(*c.find_node("Older.H.opp")).has_value());
    CHECK(d.knowledge(Role::Pro).knows(0));
    CHECK(d.knowledge(Role::Pro).value(0) == 60);
    CHECK_FALSE(d.knowledge(Role::Pro).knows(1));
    const MoveRecord& said = d.moves().back();
    CHECK(said.cost == 2);
    REQUIRE(said.disclosed.size() == 1);
    CHECK(said.disclosed[0].value == 60);
    // Cadence's two options of the paper: the verified age fact, or the health hypothesis.
    CHECK(names(c, d.legal_moves()) ==
          std::vector<std::string>{"Older.F.pro", "WorseHealth.H.pro"});
    CHECK(d.why_not(*c.find_node("Older.H.pro"))->find("attacked by Older.H.opp") !=
          std::string::npos);
    CHECK(d.why_not(*c.find_node("Older.H.opp"))->find("opp's argument") != std::string::npos);

    SUBCASE("answering with the age fact") {
        REQUIRE_FALSE(d.play(*c.find_node("Older.F.pro")).has_value());
        CHECK(d.knowledge(Role::Opp).value(0) == 70);
        // Belle can only switch to health: Older.F.opp is attacked by Cadence's fact (and fails).
        CHECK(names(c, d.legal_moves()) == std::vector<std::string>{"WorseHealth.H.opp"});
        CHECK(d.why_not(*c.find_node("Older.F.opp"))->find("attacked by Older.F.pro") !=
              std::string::npos);
        REQUIRE_FALSE(d.play(*c.find_node("WorseHealth.H.opp")).has_value());
        CHECK(names(c, d.legal_moves()) == std::vector<std::string>{"WorseHealth.F.pro"});
        REQUIRE_FALSE(d.play(*c.find_node("WorseHealth.F.pro")).has_value());
        REQUIRE(d.ended());
        CHECK(*d.end_kind() == EndKind::Convinced);
        CHECK(*d.winner() == Role::Pro);
        Outcome o = d.outcome();
        CHECK(o.spent == std::array<std::int32_t, 2>{5, 5});
        CHECK(o.objective == Role::Pro);
        CHECK(o.objective_loss() == 0);
        CHECK(o.subjective_loss(Role::Opp) == 0);
    }
    SUBCASE("switching to health") {
        REQUIRE_FALSE(d.play(*c.find_node("WorseHealth.H.pro")).has_value());
        CHECK(d.knowledge(Role::Opp).value(1) == 3);
        CHECK_FALSE(d.knowledge(Role::Opp).knows(0));
        // Belle is less ill: WorseHealth.F.opp fails, and nothing else answers.
        REQUIRE(d.ended());
        CHECK(*d.end_kind() == EndKind::Convinced);
        CHECK(*d.winner() == Role::Pro);
    }
}

TEST_CASE("a player that cannot afford any legal move concedes: agree to disagree") {
    model::Culture c = test::seat_culture();
    DialogueTables tables(c);
    auto min_cost = make_strategy("min_cost", tables);
    // Cadence may spend 4: after Older.F.pro (2) the health fact (3) is out of reach.
    Outcome o = play(c, agent("cadence", 70, 3, 4, min_cost.get()),
                     agent("belle", 60, 1, kUnlimitedBudget, min_cost.get()));
    CHECK(path(c, o) == std::vector<std::string>{"Seat.H.pro", "Older.H.opp", "Older.F.pro",
                                                 "WorseHealth.H.opp"});
    CHECK(o.end == EndKind::Conceded);
    CHECK(o.winner == Role::Opp);
    CHECK(o.objective == Role::Pro);
    CHECK(o.objective_loss() == 1);
    CHECK(o.subjective_loss(Role::Pro) == 1);
    CHECK(o.subjective_loss(Role::Opp) == 0);
    CHECK(o.subjectively_unfair());
}

TEST_CASE("a player with no legal move at all is convinced") {
    model::Culture c = test::seat_culture();
    DialogueTables tables(c);
    auto min_cost = make_strategy("min_cost", tables);
    // Cadence (50, healthy) has neither the age fact nor a health hypothesis against Belle.
    Outcome o = play(c, agent("cadence", 50, 0, 100, min_cost.get()),
                     agent("belle", 60, 1, 100, min_cost.get()));
    CHECK(path(c, o) == std::vector<std::string>{"Seat.H.pro", "Older.H.opp"});
    CHECK(o.end == EndKind::Convinced);
    CHECK(o.winner == Role::Opp);
    CHECK(o.objective == Role::Opp);
    CHECK(o.objective_loss() == 0);
    CHECK(o.subjective_loss(Role::Pro) == 0);
    CHECK(o.spent == std::array<std::int32_t, 2>{0, 2});
}

TEST_CASE(
    "budget zero: the opponent concedes at once, an unaffordable motion concedes the proponent") {
    model::Culture c = test::seat_culture();
    DialogueTables tables(c);
    auto s = make_strategy("defensive", tables);
    Outcome o = play(c, agent("cadence", 70, 3, 0, s.get()), agent("belle", 60, 1, 0, s.get()));
    CHECK(o.moves.size() == 1);
    CHECK(o.end == EndKind::Conceded);
    CHECK(o.winner == Role::Pro);

    model::Culture pricey = test::seat_culture();
    pricey.arguments[0].hypothesis_cost = 1;
    DialogueTables t2(pricey);
    Dialogue d(t2, agent("cadence", 70, 3, 0, s.get()), agent("belle", 60, 1, 0, s.get()));
    CHECK(d.ended());
    CHECK(*d.end_kind() == EndKind::Conceded);
    CHECK(*d.winner() == Role::Opp);
    CHECK(d.moves().empty());
}

TEST_CASE("each strategy picks its move in the seat culture, ties to the lowest id") {
    model::Culture c = test::seat_culture();
    DialogueTables tables(c);
    // Older.H.opp costs 2, makes 2 attacks, receives 3; WorseHealth.H.opp costs 3, makes 4,
    // receives 2.
    CHECK(tables.attacks_made(*c.find_node("Older.H.opp")) == 2);
    CHECK(tables.attacks_made(*c.find_node("WorseHealth.H.opp")) == 4);
    CHECK(tables.attacks_received(*c.find_node("Older.H.opp")) == 3);
    CHECK(tables.attacks_received(*c.find_node("WorseHealth.H.opp")) == 2);
    auto first_reply = [&](const char* strategy, std::uint64_t seed = 0) {
        auto s = make_strategy(strategy, tables);
        REQUIRE(s != nullptr);
        DialogueConfig config;
        config.seed = seed;
        Dialogue d(tables, agent("cadence", 70, 3, 100, s.get()),
                   agent("belle", 60, 1, 100, s.get()), config);
        d.step();
        return c.node_name(d.moves().back().node);
    };
    CHECK(first_reply("min_cost") == "Older.H.opp");
    CHECK(first_reply("offensive") == "WorseHealth.H.opp");
    CHECK(first_reply("defensive") == "WorseHealth.H.opp");
    CHECK(first_reply("cornering") == "WorseHealth.H.opp");
    // prudent: with Cadence able to spend only 2, WorseHealth.H.opp leaves her an answer she
    // cannot afford (WorseHealth.F.pro costs 3): a concession, so Belle raises age instead.
    auto prudent = make_strategy("prudent", tables);
    auto defensive = make_strategy("defensive", tables);
    Dialogue careful(tables, agent("cadence", 70, 3, 2, prudent.get()),
                     agent("belle", 60, 1, 10, prudent.get()));
    CHECK(c.node_name(*careful.step()) == "Older.H.opp");
    Dialogue blunt(tables, agent("cadence", 70, 3, 2, defensive.get()),
                   agent("belle", 60, 1, 10, defensive.get()));
    CHECK(c.node_name(*blunt.step()) == "WorseHealth.H.opp");
    CHECK(*blunt.end_kind() == EndKind::Conceded);
    // assured: Belle at 119 would surely verify the age fact; at 5 but seriously ill, health.
    auto assured = make_strategy("assured", tables);
    Dialogue old_belle(tables, agent("cadence", 70, 3, 100, assured.get()),
                       agent("belle", 119, 1, 100, assured.get()));
    CHECK(c.node_name(*old_belle.step()) == "Older.H.opp");
    Dialogue ill_child(tables, agent("cadence", 70, 3, 100, assured.get()),
                       agent("belle", 5, 3, 100, assured.get()));
    CHECK(c.node_name(*ill_child.step()) == "WorseHealth.H.opp");
    int older = 0;
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
        older += first_reply("random", seed) == "Older.H.opp" ? 1 : 0;
        CHECK(first_reply("random", seed) == first_reply("random", seed));
    }
    CHECK(older > 60);
    CHECK(older < 140);

    // Equal costs: min_cost's tie goes to the lower id (Older.H.opp, 3 < 7).
    model::Culture even = test::seat_culture();
    even.arguments[2].hypothesis_cost = 2;
    DialogueTables t2(even);
    auto s = make_strategy("min_cost", t2);
    Dialogue d(t2, agent("c", 70, 3, 100, s.get()), agent("b", 60, 1, 100, s.get()));
    CHECK(even.node_name(*d.step()) == "Older.H.opp");
}

TEST_CASE("the four paper strategies play the seat dispute to the hand-checked ends") {
    model::Culture c = test::seat_culture();
    DialogueTables tables(c);
    struct Case {
        const char* strategy;
        std::vector<std::string> moves;
    };
    // Cadence (70, serious) vs Belle (60, minor), unlimited budgets.
    const Case cases[] = {
        {"min_cost",
         {"Seat.H.pro", "Older.H.opp", "Older.F.pro", "WorseHealth.H.opp", "WorseHealth.F.pro"}},
        {"offensive", {"Seat.H.pro", "WorseHealth.H.opp", "WorseHealth.F.pro"}},
        {"defensive", {"Seat.H.pro", "WorseHealth.H.opp", "WorseHealth.F.pro"}},
    };
    for (const Case& k : cases) {
        CAPTURE(k.strategy);
        auto s = make_strategy(k.strategy, tables);
        Outcome o = play(c, agent("cadence", 70, 3, kUnlimitedBudget, s.get()),
                         agent("belle", 60, 1, kUnlimitedBudget, s.get()));
        CHECK(path(c, o) == k.moves);
        CHECK(o.winner == Role::Pro);
        CHECK(o.end == EndKind::Convinced);
    }
}

TEST_CASE("per-feature accounting charges only newly disclosed features") {
    model::Culture c = test::seat_culture();
    c.accounting = model::Accounting::PerFeature;
    DialogueTables tables(c);
    Dialogue d(tables, agent("cadence", 70, 3, 100), agent("belle", 60, 1, 100));
    REQUIRE_FALSE(d.play(*c.find_node("Older.H.opp")).has_value());
    CHECK(d.moves().back().cost == 2); // age costs 2
    REQUIRE_FALSE(d.play(*c.find_node("Older.F.pro")).has_value());
    CHECK(d.moves().back().cost == 2);
    REQUIRE_FALSE(d.play(*c.find_node("WorseHealth.H.opp")).has_value());
    CHECK(d.moves().back().cost == 3); // health costs 3
    // Cadence has disclosed age, not health: the health fact costs 3.
    CHECK(d.cost_of(*c.find_node("WorseHealth.F.pro")) == 3);
    REQUIRE_FALSE(d.play(*c.find_node("WorseHealth.F.pro")).has_value());
    CHECK(d.spent(Role::Pro) == 5);
    CHECK(d.moves().back().disclosed[0].fresh);
}

TEST_CASE("bad setups and bad moves are refused with a reason") {
    model::Culture c = test::seat_culture();
    DialogueTables tables(c);
    CHECK_THROWS_AS(Dialogue(tables, Player{"x", {1}, 1, nullptr}, agent("b", 1, 1, 1)),
                    std::invalid_argument);
    DialogueConfig not_motion;
    not_motion.motion = 1;
    CHECK_THROWS_AS(Dialogue(tables, agent("a", 1, 1, 1), agent("b", 1, 1, 1), not_motion),
                    std::invalid_argument);
    Dialogue d(tables, agent("a", 70, 3, 100), agent("b", 60, 1, 100));
    CHECK(d.play(999)->find("no node 999") != std::string::npos);
    CHECK(d.play(*c.find_node("Older.F.pro"))->find("pro's argument") != std::string::npos);
    CHECK(d.play(*c.find_node("WorseHealth.F.opp"))->find("does not attack") != std::string::npos);
    CHECK(d.moves().size() == 1);
    CHECK_FALSE(d.step().has_value()); // no strategy: the caller drives
    CHECK_THROWS_AS(d.run(), std::logic_error);
}

TEST_CASE("the strategy registry lists built-ins and accepts user strategies") {
    auto names = strategy_names();
    REQUIRE(names.size() >= 7);
    CHECK(names[0] == "random");
    CHECK(names[3] == "defensive");
    CHECK(names[4] == "cornering");
    CHECK(names[5] == "prudent");
    CHECK(names[6] == "assured");
    CHECK_FALSE(strategy_description("offensive").empty());
    model::Culture c = test::seat_culture();
    DialogueTables tables(c);
    CHECK(make_strategy("nope", tables) == nullptr);
    bool added =
        register_strategy("highest_id", "the highest node id", [](const DialogueTables& t) {
            return std::make_unique<RankingStrategy>("highest_id", t,
                                                     [](NodeId n) { return -std::int64_t{n}; });
        });
    CHECK(added);
    CHECK_FALSE(register_strategy("min_cost", "", nullptr));
    auto s = make_strategy("highest_id", tables);
    REQUIRE(s != nullptr);
    Dialogue d(tables, agent("a", 70, 3, 100, s.get()), agent("b", 60, 1, 100, s.get()));
    CHECK(c.node_name(*d.step()) == "WorseHealth.H.opp");
}

TEST_CASE("parse_budget: one rule for every place a user writes a budget") {
    auto value = [](std::string_view text) { return std::get<std::int32_t>(parse_budget(text)); };
    auto error = [](std::string_view text) { return std::get<std::string>(parse_budget(text)); };
    CHECK(value("0") == 0);
    CHECK(value("2147483646") == 2147483646);
    CHECK(value("unlimited") == kUnlimitedBudget);
    CHECK(value("inf") == kUnlimitedBudget);
    // 2^31 - 1 is the sentinel: a finite budget that large must not silently become unlimited.
    CHECK(error("2147483647").find("too large") != std::string::npos);
    CHECK(error("99999999999999999999999").find("too large") != std::string::npos);
    CHECK(error("-1").find("negative") != std::string::npos);
    CHECK(error("").find("empty") != std::string::npos);
    CHECK(error("12x").find("not a number") != std::string::npos);
    CHECK(error(" 1").find("not a number") != std::string::npos);
}
