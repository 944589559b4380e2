// Attack clauses: names, ranges, `below`, `except`, and the errors around them.
#include "helpers.h"

#include <algorithm>
#include <doctest/doctest.h>

using namespace culture;
using test::codes;

namespace {

std::string chain(int n, std::string_view attacks_of_last) {
    std::string text = "culture t\nfeature x: int 0..9\nmotion M \"m\"\n";
    for (int i = 1; i <= n; ++i) {
        text += "argument A" + std::to_string(i) + " \"a\" { fact: self.x > other.x attacks " +
                (i == n ? std::string(attacks_of_last) : "M") + " }\n";
    }
    return text;
}

} // namespace

TEST_CASE("`attacks below except` gives every earlier argument but the exceptions") {
    const auto out = test::compile(chain(6, "below except A2, A4"));
    INFO(out.render());
    REQUIRE(out.ok());
    std::vector<model::Attack> from_last;
    for (const model::Attack& a : out.culture->attacks) {
        if (a.attacker == 6) {
            from_last.push_back(a);
        }
    }
    // A6 (id 6) attacks M (0), A1 (1), A3 (3), A5 (5).
    CHECK(from_last == std::vector<model::Attack>{{6, 0}, {6, 1}, {6, 3}, {6, 5}});
}

TEST_CASE("ranges follow declaration order and clauses add up") {
    const auto out = test::compile(chain(6, "A1..A3 except A2\n attacks M, A5"));
    REQUIRE(out.ok());
    std::vector<model::Attack> from_last;
    for (const model::Attack& a : out.culture->attacks) {
        if (a.attacker == 6) {
            from_last.push_back(a);
        }
    }
    CHECK(from_last == std::vector<model::Attack>{{6, 0}, {6, 1}, {6, 3}, {6, 5}});
    // Attacks come out sorted and unique.
    const auto& all = out.culture->attacks;
    CHECK(
        std::is_sorted(all.begin(), all.end(), [](const model::Attack& x, const model::Attack& y) {
            return std::pair{x.attacker, x.target} < std::pair{y.attacker, y.target};
        }));
}

TEST_CASE("targets may be declared later in the file") {
    const auto out = test::compile(R"(culture t
feature x: int 0..9
motion M "m"
argument B "b" { fact: self.x > other.x attacks A }
argument A "a" { fact: self.x > other.x attacks M }
)");
    CHECK(out.ok());
}

TEST_CASE("attack errors: self, motion on motion, unknown, duplicate, backwards range, except") {
    const auto out = test::compile(R"(culture t
feature x: int 0..9
motion M "m"
motion N "n" attacks M
argument A "a" { fact: self.x > other.x attacks A, Nobody }
argument B "b" { fact: self.x > other.x attacks M, M }
argument C "c" { fact: self.x > other.x attacks B..A }
argument D "d" { fact: self.x > other.x attacks A..B except C }
argument E "e" { fact: self.x > other.x attacks A..F }
argument F "f" { fact: self.x > other.x attacks M }
)");
    CHECK(codes(out) ==
          std::vector<std::string>{"E051", "E050", "E052", "E053", "E054", "E055", "E050"});
    CHECK(out.render().find("error[E050]: `A` attacks itself") != std::string::npos);
}

TEST_CASE("a culture without a motion is an error") {
    const auto out = test::compile("culture t\nfeature x: int 0..9\n"
                                   "argument A \"a\" { fact: self.x > other.x }\n");
    CHECK(test::has_code(out, "E056"));
}
