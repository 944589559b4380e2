#include "culture/repl/session.h"
#include "test_cultures.h"

#include <doctest/doctest.h>
#include <sstream>

using namespace culture;

namespace {

// Runs one line and returns what it printed.
std::string run(repl::Session& s, std::string_view line) {
    std::ostringstream out;
    CHECK(s.execute(line, out));
    return out.str();
}

bool contains(const std::string& text, std::string_view part) {
    return text.find(part) != std::string::npos;
}

} // namespace

TEST_CASE("bad commands print an error and never end the session") {
    repl::Session s(test::seat_culture());
    CHECK(run(s, "frobnicate") ==
          "error: unknown command 'frobnicate' (type `help` for the list)\n");
    CHECK(run(s, "hyp Older") == "error: usage: hyp ARGUMENT AGENT\n");
    CHECK(run(s, "hyp Younger belle") ==
          "error: unknown argument 'Younger' (arguments: Seat, Older, WorseHealth)\n");
    CHECK(contains(run(s, "hyp Older nobody"), "unknown agent 'nobody' (agents: belle, cadence"));
    CHECK(run(s, "moves") == "error: no dialogue yet: start one with `start PRO OPP`\n");
    CHECK(contains(run(s, "start belle cadence strategy sneaky"),
                   "unknown strategy 'sneaky' (strategies: random, min_cost"));
    CHECK(run(s, "start belle cadence budget -1") ==
          "error: budget -1 is negative (a privacy budget is >= 0)\n");
    CHECK(contains(run(s, "agent x age=500 health=minor"), "expected int 0..120"));
    CHECK(run(s, "help \"unterminated") == "error: unterminated \" quote\n");
    CHECK(run(s, "") == "");
    CHECK(run(s, "# a comment") == "");
    CHECK(s.error_count() == 9);
    std::ostringstream out;
    CHECK_FALSE(s.execute("quit", out));
}

TEST_CASE("hypothesis and fact queries") {
    repl::Session s(test::seat_culture());
    CHECK(contains(run(s, "hyp Older belle"), "yes: belle may raise Older.H"));
    run(s, "agent hale age=30 health=healthy");
    CHECK(contains(run(s, "hyp WorseHealth hale"), "no: hale may not raise WorseHealth.H"));
    CHECK(contains(run(s, "fact Older belle cadence"), "holds"));
    CHECK(contains(run(s, "fact Older cadence belle"), "fails"));
    // Without a dialogue the speaker knows nothing of the other: unknown.
    CHECK(contains(run(s, "fact Older belle cadence --from belle"), "unknown"));
    run(s, "start cadence belle budget 10");
    run(s, "move Older.H.opp");
    // Belle disclosed her age: Cadence can now tell the fact fails for her.
    CHECK(contains(run(s, "fact Older cadence belle --from cadence"), "fails"));
    CHECK(contains(run(s, "knows cadence"), "cadence knows of belle: age=60"));
    CHECK(contains(run(s, "knows belle"), "belle knows of cadence: nothing"));
}

TEST_CASE("stepping through the paper's Example 1") {
    model::Culture c = test::seat_culture();
    repl::Session s(std::move(c));
    CHECK(contains(run(s, "start cadence belle budget 10"),
                   "1. Cadence: I think I should have this seat."));
    const std::string options = run(s, "moves");
    CHECK(contains(options, "Older.H.opp"));
    CHECK(contains(options, "WorseHealth.H.opp"));
    CHECK(contains(run(s, "move Older.H.opp"), "Belle: I may be older than you; my age is 60."));
    // Cadence is younger: the age fact is not hers to play, health is.
    CHECK(contains(run(s, "move Older.F.pro"), "error: Older.F.pro may not be played"));
    CHECK(contains(run(s, "attackers Older.H.opp"), "WorseHealth.H.pro"));
    CHECK(contains(run(s, "move WorseHealth.H.pro"), "Belle is convinced"));
    CHECK(contains(run(s, "state"), "over: cadence wins, belle convinced"));
    CHECK(contains(run(s, "undo"), "took back 1 move; cadence to move"));
    CHECK(contains(run(s, "auto"), "Belle is convinced"));
    CHECK(s.error_count() == 1);
}

TEST_CASE("acceptance and the objective outcome") {
    repl::Session s(test::seat_culture());
    const std::string all = run(s, "accept Seat.H.pro");
    CHECK(contains(all, "grounded              no"));
    CHECK(contains(all, "credulous preferred   yes"));
    CHECK(
        contains(run(s, "accept Seat.H.pro sceptical cadence belle"), "sceptical preferred   yes"));
    CHECK(
        contains(run(s, "accept Seat.H.pro sceptical belle cadence"), "sceptical preferred   no"));
    CHECK(contains(run(s, "objective belle cadence"), "cadence (opp) should win"));
    CHECK(contains(run(s, "accept Older.F.pro cadence belle"), "removed"));
}

TEST_CASE("tab completion offers commands, then the names a command takes") {
    repl::Session s(test::seat_culture());
    CHECK(s.complete("ag", "ag") == std::vector<std::string>{"agents", "agent"});
    CHECK(s.complete("hyp O", "O") == std::vector<std::string>{"Older"});
    CHECK(s.complete("hyp Older b", "b") == std::vector<std::string>{"belle"});
    CHECK(s.complete("move Older.H", "Older.H") ==
          std::vector<std::string>{"Older.H.pro", "Older.H.opp"});
    CHECK(s.complete("start belle cadence strategy d", "d") ==
          std::vector<std::string>{"defensive"});
    CHECK(s.complete("agent x a", "a") == std::vector<std::string>{"age="});
    CHECK(s.complete("quit ", "").empty());
}

TEST_CASE("the prompt shows the dialogue") {
    repl::Session s(test::seat_culture());
    CHECK(s.prompt() == "seat> ");
    run(s, "start cadence belle");
    CHECK(s.prompt() == "seat[cadence vs belle, belle to move]> ");
}
