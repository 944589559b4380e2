// Malformed input of any kind gives diagnostics, never a crash or a hang.
#include "helpers.h"

#include <algorithm>
#include <doctest/doctest.h>
#include <random>

using namespace culture;
using test::has_code;

namespace {

std::string argument_with_fact(const std::string& fact) {
    return "culture t\nfeature x: int 0..9\nmotion M \"m\"\nargument A \"a\" { fact: " + fact +
           " attacks M }\n";
}

std::string repeat(std::string_view s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) {
        out += s;
    }
    return out;
}

} // namespace

TEST_CASE("syntax errors are rewritten into E001 with what was expected") {
    const auto out = test::compile("culture t\nfeature x: int 0..9 cost\nmotion M \"m\"\n");
    REQUIRE(has_code(out, "E001"));
    const std::string text = out.render();
    CHECK(text.find("test.culture:3:1: error[E001]: unexpected `motion`; expected") !=
          std::string::npos);
    CHECK(text.find(" 3 | motion M \"m\"\n   | ^^^^^^") != std::string::npos);
}

TEST_CASE("lexical errors: bad characters, unterminated strings and comments, big integers") {
    CHECK(has_code(test::compile("culture t\nfeature x: int 0..9 $\n"), "E002"));
    CHECK(has_code(test::compile("culture t \"no end\nmotion M \"m\"\n"), "E003"));
    CHECK(has_code(test::compile("culture t\n/* open comment\nmotion M \"m\"\n"), "E001"));
    CHECK(has_code(test::compile("culture t\nfeature x: int 0..99999999999\n"), "E005"));
    CHECK(has_code(test::compile("culture t \"bad \\q escape\"\nmotion M \"m\"\n"), "E007"));
    CHECK(has_code(test::compile(""), "E010"));
}

TEST_CASE("10,000-deep nesting is an error, not a stack overflow") {
    CHECK(has_code(
        test::compile(argument_with_fact(repeat("(", 10000) + "true" + repeat(")", 10000))),
        "E004"));
    CHECK(has_code(test::compile(argument_with_fact(repeat("not ", 10000) + "true")), "E004"));
    CHECK(has_code(test::compile(argument_with_fact(repeat("if true then ", 10000) + "true" +
                                                    repeat(" else false", 10000))),
                   "E004"));
    CHECK(has_code(test::compile(argument_with_fact("self.x > " + repeat("- ", 10000) + "1")),
                   "E004"));
    // A long flat chain is fine for the parser, and bounded by the AST height limit.
    CHECK(has_code(test::compile(argument_with_fact(repeat("true or ", 5000) + "true")), "E004"));
    const auto ok = test::compile(argument_with_fact(repeat("true or ", 500) + "true"));
    CHECK(ok.ok());
}

TEST_CASE("contextual keywords read as names do not hide nesting, nor count as nesting") {
    // `fact` and `def` begin items, which restart the nesting count; as names inside an
    // expression they must not.
    const std::string helper = "culture t\nfeature x: int 0..9\nmotion M \"m\"\n";
    const std::string use = "argument A \"a\" { fact: f(self.x) > 0 attacks M }\n";
    CHECK(has_code(test::compile(helper + "def f(fact: int) = " +
                                 repeat("if fact > 0 then 1 else ", 10000) + "0\n" + use),
                   "E004"));
    CHECK(has_code(test::compile(helper + "def def(v: int) = v\ndef f(v: int) = " +
                                 repeat("if def(v) > 0 then 1 else ", 10000) + "0\n" + use),
                   "E004"));
    // A flat chain of them is an operand after operand, not a run of prefix minuses.
    const auto ok =
        test::compile(helper + "def f(cost: int) = " + repeat("cost - ", 500) + "cost\n" + use);
    CHECK(ok.ok());
}

TEST_CASE("deep helper chains and exponential helper blow-up are bounded") {
    std::string text = "culture t\nfeature x: int 0..9\nmotion M \"m\"\n";
    text += "def h0(v: int) = v\n";
    for (int i = 1; i <= 40; ++i) {
        text += "def h" + std::to_string(i) + "(v: int) = h" + std::to_string(i - 1) + "(v) + h" +
                std::to_string(i - 1) + "(v)\n";
    }
    text += "argument A \"a\" { fact: h40(self.x) > 0 attacks M }\n";
    const auto out = test::compile(text);
    CHECK_FALSE(out.ok());
    CHECK(has_code(out, "E004"));
}

TEST_CASE("binary garbage and a 10 MB line give diagnostics") {
    std::mt19937 rng(42);
    std::string garbage(64 * 1024, '\0');
    for (char& c : garbage) {
        c = static_cast<char>(rng() & 0xff);
    }
    const auto out = test::compile(garbage);
    CHECK_FALSE(out.ok());
    CHECK(out.error_count() <= 101);
    CHECK_FALSE(out.render().empty());

    const auto long_line = test::compile("culture t \"" + std::string(10 * 1024 * 1024, 'a') +
                                         "\" " + std::string(1000, '@') + "\n");
    CHECK(has_code(long_line, "E002"));
    CHECK(long_line.render().size() < 4096); // excerpts are cut, not printed whole
}

TEST_CASE("an unreadable file is E006") {
    const auto out = compiler::compile_file("/nonexistent/dir/x.culture", test::test_options());
    CHECK(test::codes(out) == std::vector<std::string>{"E006"});
    CHECK(out.render().find("error[E006]") != std::string::npos);
}

TEST_CASE("at the error limit, notes stay with their error, not with E057") {
    // 102 duplicate arguments: each duplicate is E020 with the note "first declared here".
    std::string source = "culture t\nmotion M \"m\"\nargument A \"a\" { fact: true attacks M }\n";
    for (int i = 0; i < 102; ++i) {
        source += "argument A \"a\" { fact: true attacks M }\n";
    }
    const auto out = test::compile(source);
    const auto limit =
        std::find_if(out.diagnostics.begin(), out.diagnostics.end(),
                     [](const auto& d) { return d.code == diagnostics::Code::E057; });
    REQUIRE(limit != out.diagnostics.end());
    CHECK(limit->notes.empty());
    for (const auto& d : out.diagnostics) {
        if (d.code == diagnostics::Code::E020) {
            CHECK(d.notes.size() == 1);
        }
    }
}
