// Warnings: attack cycles, unreachable arguments, unread features, facts that can never hold.
// Soundness matters as much as detection: a satisfiable verifier must never be flagged.
#include "helpers.h"

#include <doctest/doctest.h>

using namespace culture;
using test::codes;

TEST_CASE("an attack cycle lists every argument in it, at the attack that closes it (W001)") {
    const auto out = test::compile(R"(culture t
feature x: int 0..9
motion M "m"
argument A "a" { fact: self.x > other.x attacks M, C }
argument B "b" { fact: self.x > other.x attacks A }
argument C "c" { fact: self.x > other.x attacks B }
)");
    REQUIRE(out.ok()); // warnings do not block
    CHECK(codes(out) == std::vector<std::string>{"W001"});
    const std::string text = out.render();
    CHECK(text.find("attack cycle among 3 arguments: `A`, `B`, `C`") != std::string::npos);
    // A attacks C, declared after it: that attack closes the cycle, and is where W001 points.
    CHECK(text.find("closed by `A` attacking `C`, declared after it: A -> C -> B -> A") !=
          std::string::npos);
    CHECK(text.find("test.culture:4:52: warning[W001]") != std::string::npos);
    CHECK(text.find("note: `C` attacks `B` here") != std::string::npos);
    CHECK(text.find("note: `B` attacks `A` here") != std::string::npos);
}

TEST_CASE("two cycles get one W001 each, each at its own closing attack") {
    const auto out = test::compile(R"(culture t
feature x: int 0..9
motion M "m"
argument A "a" { fact: self.x > other.x attacks M, B }
argument B "b" { fact: self.x > other.x attacks A }
argument C "c" { fact: self.x > other.x attacks A..B, D }
argument D "d" { fact: self.x > other.x attacks below except A, B }
)");
    REQUIRE(out.ok());
    CHECK(codes(out) == std::vector<std::string>{"W001", "W001"});
    const std::string text = out.render();
    CHECK(text.find("closed by `A` attacking `B`") != std::string::npos);
    CHECK(text.find("closed by `C` attacking `D`, declared after it: C -> D -> C") !=
          std::string::npos);
    CHECK(text.find("note: `D` attacks `C` here") != std::string::npos);
}

TEST_CASE("an argument with no chain of attacks to a motion is unreachable (W002)") {
    const auto out = test::compile(R"(culture t
feature x: int 0..9
motion M "m"
argument A "a" { fact: self.x > other.x attacks M }
argument B "b" { fact: self.x > other.x }
argument C "c" { fact: self.x > other.x attacks B }
argument D "d" { fact: self.x > other.x attacks A }
)");
    CHECK(codes(out) == std::vector<std::string>{"W002", "W002"});
    CHECK(out.render().find("`B` can never be uttered") != std::string::npos);
}

TEST_CASE("a feature no verifier reads is reported (W003)") {
    const auto out = test::compile(R"(culture t
feature x: int 0..9
feature unused: bool
motion M "m"
argument A "a" { fact: self.x > other.x attacks M }
population { require self.unused or true }
)");
    CHECK(codes(out) == std::vector<std::string>{"W003"});
}

TEST_CASE("facts and hypotheses that can never hold (W004, W005), soundly") {
    const auto out = test::compile(R"(culture t
feature x: int 0..9
feature one: enum { only }
feature big: int 0..100000
motion M "m"
argument Never "n" { fact: self.x > 20 attacks M }
argument Tie "t" { fact: self.one > other.one attacks M }
argument Contradiction "c" { fact: self.x > other.x and other.x > self.x attacks M }
argument NoHyp "h" { hypothesis: self.x < 0 fact: self.x > other.x attacks M }
argument Fine "f" { fact: self.x * 2 == other.x + 1 attacks M }
argument Wide "w" { fact: self.big - other.big == 99999 attacks M }
argument DivZero "d" { fact: 10 / (self.x - other.x) > 3 attacks M }
)");
    INFO(out.render());
    REQUIRE(out.ok());
    CHECK(codes(out) == std::vector<std::string>{"W004", "W004", "W004", "W005"});
}

TEST_CASE("the example cultures compile without warnings") {
    for (const char* name : {"seat", "boat"}) {
        const auto out = compiler::compile_file(
            std::string(CULTURE_EXAMPLES_DIR) + "/" + name + ".culture", test::test_options());
        INFO(out.render());
        CHECK(out.ok());
        CHECK(out.warning_count() == 0);
    }
}

TEST_CASE("warnings can be switched off") {
    compiler::CompileOptions options = test::test_options();
    options.warnings = false;
    const auto out = test::compile(R"(culture t
feature x: int 0..9
motion M "m"
argument B "b" { fact: self.x > 20 }
)",
                                   options);
    CHECK(out.ok());
    CHECK(out.diagnostics.empty());
}

TEST_CASE("int32-wide domains: no overflow, no false W004/W005") {
    const auto out = test::compile(R"(culture t
feature big: int -2147483648..2147483647
motion M "m"
argument Square "a" { hypothesis: self.big * self.big > 0 fact: self.big > other.big attacks M }
argument Exact "e" { hypothesis: self.big == 12345 fact: self.big > other.big attacks M }
argument Modulo "f" { hypothesis: self.big % 1000 == 7 fact: self.big - other.big > 2147483000 attacks M }
)");
    INFO(out.render());
    REQUIRE(out.ok());
    CHECK(out.diagnostics.empty());
}
