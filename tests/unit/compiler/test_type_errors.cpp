// Name resolution and type errors: each is reported with its code, and all are collected.
#include "helpers.h"

#include <doctest/doctest.h>
#include <fmt/format.h>

using namespace culture;
using test::codes;
using test::compile;
using test::has_code;

namespace {

compiler::CompileOutput with_prelude(std::string_view body) {
    return compile(std::string(test::kPrelude) + std::string(body));
}

} // namespace

TEST_CASE("a hypothesis that reads `other` is rejected (E032)") {
    const auto out = with_prelude(R"(
argument Older "I am older." {
    hypothesis: self.age > other.age
    fact: self.age > other.age
    attacks Seat
})");
    CHECK_FALSE(out.ok());
    CHECK(codes(out) == std::vector<std::string>{"E032"});
    CHECK(out.render().find("test.culture:7:28: error[E032]") != std::string::npos);
}

TEST_CASE("type mismatches name both types (E030) and verifiers must be bool (E031)") {
    const auto out = with_prelude(R"(
argument A "a" { fact: self.age > other.health  attacks Seat }
argument B "b" { fact: self.age + 1  attacks Seat }
argument C "c" { fact: self.health > 3  attacks Seat }
argument D "d" { fact: true and self.age  attacks Seat }
argument E "e" { fact: (self.age > 1) < true  attacks Seat })");
    CHECK(codes(out) == std::vector<std::string>{"E030", "E031", "E030", "E030", "E030"});
    CHECK(out.render().find("`>` compares int with enum `health`") != std::string::npos);
}

TEST_CASE("enum values resolve by the type they are compared with") {
    const auto ok = with_prelude(R"(
feature mood: enum { calm, minor } cost 1
argument A "a" {
    hypothesis: minor < self.health and self.mood == minor
    fact: self.health in { minor, chronic } and other.health in healthy..chronic
    attacks Seat
})");
    INFO(ok.render());
    CHECK(ok.ok());

    const auto ambiguous = with_prelude(R"(
feature mood: enum { calm, minor } cost 1
def m() = minor
argument A "a" { fact: m() == m()  attacks Seat })");
    CHECK(has_code(ambiguous, "E024"));

    const auto unknown = with_prelude(R"(
argument A "a" { fact: self.health > healty  attacks Seat })");
    CHECK(codes(unknown) == std::vector<std::string>{"E023"});
}

TEST_CASE("unknown names, duplicate declarations and missing verifiers") {
    const auto out = with_prelude(R"(
feature age: bool
argument A "a" { fact: self.weight > 1  attacks Seat }
argument A "again" { fact: nope(age)  attacks Seat }
argument B "b" { attacks Seat }
agent x { age = 500 }
)");
    CHECK(codes(out) ==
          std::vector<std::string>{"E020", "E022", "E020", "E021", "E039", "E042", "E038"});
    // The duplicate points back at the first declaration.
    const std::string text = out.render();
    CHECK(text.find("note: first declared here") != std::string::npos);
}

TEST_CASE("helpers: arity, feature parameters, recursion") {
    const auto out = with_prelude(R"(
def older(f: feature) = self.f > other.f
def loop(f: feature) = loop(f)
argument A "a" { fact: older(age, age)  attacks Seat }
argument B "b" { fact: older(self.age > 1)  attacks Seat }
argument C "c" { fact: loop(age)  attacks Seat }
)");
    // The recursion is reported where C uses the helper (with a note into `loop`).
    CHECK(codes(out) == std::vector<std::string>{"E033", "E034", "E035"});
}

TEST_CASE("population constraints read only self; distributions fit their features") {
    const auto out = with_prelude(R"(
argument A "a" { fact: self.age > other.age  attacks Seat }
population {
    age ~ uniform 10..200
    health ~ { healthy: 1, sick: 2 }
    require self.age > other.age
})");
    // The population's errors do not hide the arguments' warning (no verifier reads `health`).
    CHECK(codes(out) == std::vector<std::string>{"W003", "E038", "E038", "E041"});
}

TEST_CASE("an agent's own error stops only its own population check (E042 beside E063)") {
    // `young` omits `health` (E042): its values are not all the author's, so it is not checked
    // against the population (its age would break the `require`); `old` still is.
    const auto out = with_prelude(R"(
argument A "a" { fact: self.age > other.age and self.health > other.health  attacks Seat }
agent young { age = 5 }
agent old { age = 90, health = minor }
agent fine { age = 40, health = healthy }
population {
    age ~ uniform 18..80
    require self.age >= 18 and self.age <= 80
})");
    CHECK(codes(out) == std::vector<std::string>{"E042", "E063"});
    const std::string text = out.render();
    CHECK(text.find("agent `young` does not give `health`") != std::string::npos);
    CHECK(text.find("sample agent `old` breaks") != std::string::npos);
    CHECK(text.find("sample agent `young`") == std::string::npos);
}

TEST_CASE("several errors are all reported in source order") {
    const auto out = with_prelude(R"(
argument A "a" { fact: self.nope > 1  attacks Seat }
argument B "b" { hypothesis: other.age > 1 fact: self.age > 1  attacks Nobody })");
    CHECK(codes(out) == std::vector<std::string>{"E022", "E032", "E052"});
}

TEST_CASE("a long chain of type names resolves with its bounds; a cycle of any length is E021") {
    std::string chain = "culture t\n";
    for (int i = 0; i < 500; ++i) {
        chain += fmt::format("type T{} = T{}\n", i, i + 1);
    }
    chain += "type T500 = int 3..7\nfeature x: T0\nmotion M \"m\"\n";
    const auto ok = compile(chain);
    INFO(ok.render());
    REQUIRE(ok.ok());
    CHECK(ok.culture->features[0].min == 3);
    CHECK(ok.culture->features[0].max == 7);
    const auto cycle = compile("culture t\ntype A = B\ntype B = C\ntype C = A\nmotion M \"m\"\n");
    CHECK(codes(cycle) == std::vector<std::string>{"E021"});
    CHECK(cycle.diagnostics.at(0).message.find("(A -> B -> C -> A)") != std::string::npos);
}
