// Templates and helpers are expanded in place; the result is the same as writing it out.
#include "helpers.h"

#include <doctest/doctest.h>

using namespace culture;
using test::codes;

TEST_CASE("a template gives an argument both verifiers") {
    const auto out = test::compile(std::string(test::kPrelude) + R"(
template ranked(f: feature) {
    hypothesis: self.f > lowest(f)
    fact: self.f >= other.f
}
argument Older "I am older." cost 2 = ranked(age) attacks Seat
argument Sicker "I am sicker." cost hypothesis 1, fact 4 = ranked(health) attacks Seat, Older
)");
    INFO(out.render());
    REQUIRE(out.ok());
    const model::Culture& c = *out.culture;
    CHECK(c.arguments[1].hypothesis_cost == 2);
    CHECK(c.arguments[2].hypothesis_cost == 1);
    CHECK(c.arguments[2].fact_cost == 4);
    CHECK(c.attacks.size() == 3);
    CHECK(c.arguments[2].fact_discloses == std::vector<model::FeatureId>{1});
}

TEST_CASE("helpers take features and values, nest, and see the std library") {
    compiler::CompileOptions options = test::test_options();
    options.dump_ir = true;
    const auto out = test::compile(std::string(test::kPrelude) + R"(
import std.compare
def margin(f: feature, by: int) = self.f - other.f >= by
def clearly_older() = margin(age, 10) and higher(age)
argument A "a" { hypothesis: above_lowest(health) fact: clearly_older() attacks Seat }
)",
                                   options);
    INFO(out.render());
    REQUIRE(out.ok());
    CHECK(out.ir_dump.find("fact: (and (>= (- self.age other.age) 10) (> self.age other.age))") !=
          std::string::npos);
    CHECK(out.ir_dump.find("hypothesis: (> self.health healthy)") != std::string::npos);
}

TEST_CASE("template errors: unknown template, wrong arity, a helper used as a template") {
    const auto out = test::compile(std::string(test::kPrelude) + R"(
def h(f: feature) = self.f > other.f
template t(f: feature) { fact: self.f > other.f }
argument A "a" = nope(age) attacks Seat
argument B "b" = t(age, health) attacks Seat
argument C "c" = h(age) attacks Seat
argument D "d" { fact: t(age) attacks Seat }
)");
    CHECK(codes(out) == std::vector<std::string>{"E021", "E033", "E021", "E021"});
}

TEST_CASE("declarations are checked on their own once: a used one's error is not repeated") {
    const std::string decls = R"(
def reads(f: feature) = self.f >= other.f
def twice(f: feature) = reads(f)
template claims(f: feature) {
    hypothesis: twice(f)
    fact: reads(f)
}
def wrong(n: int) = n and true
def calls_wrong(n: int) = wrong(n) or n > 1
)";
    // Unused: the hypothesis reading `other` through two helpers, and `wrong` (not again for
    // `calls_wrong`, which only calls it).
    const auto unused = test::compile(std::string(test::kPrelude) + decls);
    INFO(unused.render());
    // The arguments are sound, so their warnings come in the same run: no verifier reads the
    // prelude's two features.
    CHECK(codes(unused) == std::vector<std::string>{"W003", "W003", "E032", "E030"});
    // Used: each error once, at the use (with its note inside), none at the declarations.
    const auto used = test::compile(std::string(test::kPrelude) + decls + R"(
argument A "a" = claims(age) attacks Seat
argument B "b" { fact: calls_wrong(3) attacks Seat }
)");
    INFO(used.render());
    CHECK(codes(used) == std::vector<std::string>{"E032", "E030"});
    for (const compiler::Diagnostic& d : used.diagnostics) {
        CHECK(d.notes.size() >= 1);
    }
}
