// Verifier bytecode: three-valued semantics need no special code (the VM's Kleene AND/OR and
// unknown propagation do it), so the tests pin the instruction sequence and max_stack.
#include "culture/model/disassemble.h"
#include "culture/model/opcodes.h"
#include "helpers.h"

#include <algorithm>
#include <doctest/doctest.h>

using namespace culture;

namespace {

// The opcode names of a chunk, in order, decoded from the bytes.
std::vector<std::string> opcodes(const model::Culture& c, model::ChunkId id) {
    std::vector<std::string> names;
    const model::Chunk& chunk = c.chunks.at(id);
    for (std::uint32_t pc = chunk.offset; pc < chunk.offset + chunk.size;) {
        const auto op = c.code[pc];
        names.emplace_back(model::kOpcodeNames[op]);
        pc += 1U + model::kOperandBytes[op];
    }
    return names;
}

model::Culture build(std::string_view body) {
    const auto out = test::compile(std::string(test::kPrelude) + std::string(body));
    INFO(out.render());
    REQUIRE(out.ok());
    return *out.culture;
}

} // namespace

TEST_CASE("a fact over other compiles to loads, Kleene AND/OR and RETURN") {
    const model::Culture c = build(R"(
argument A "a" {
    hypothesis: self.health > healthy
    fact: self.age > other.age or (self.health >= other.health and not (other.age < 18))
    attacks Seat
})");
    const model::Argument& a = c.arguments[1];
    CHECK(c.chunks[a.hypothesis].label == "A.hypothesis");
    CHECK(opcodes(c, a.hypothesis) ==
          std::vector<std::string>{"LOAD_SELF", "PUSH_CONST", "GT", "RETURN"});
    CHECK(opcodes(c, a.fact) ==
          std::vector<std::string>{"LOAD_SELF", "LOAD_OTHER", "GT", "LOAD_SELF", "LOAD_OTHER", "GE",
                                   "LOAD_OTHER", "PUSH_CONST", "LT", "NOT", "AND", "OR", "RETURN"});
    CHECK(c.chunks[a.fact].max_stack == 4);
    CHECK(c.chunks[a.hypothesis].max_stack == 2);
    // The disassembly (what `culture dump --bytecode` prints) lists the same instructions in
    // the same order, with feature names resolved.
    const std::string text = model::disassemble(c, a.fact);
    std::size_t at = 0;
    for (const std::string& name : opcodes(c, a.fact)) {
        at = text.find(name, at);
        CHECK_MESSAGE(at != std::string::npos, name);
        if (at == std::string::npos) {
            break;
        }
        at += name.size();
    }
    CHECK(text.find("LOAD_OTHER  age") != std::string::npos);
    CHECK(text.find("LOAD_OTHER  health") != std::string::npos);
    CHECK(model::validate_chunk(c, a.fact).empty());
    CHECK(model::validate_chunk(c, a.hypothesis).empty());
    // Fact disclosure: everything read through self or other; the hypothesis adds its own.
    CHECK(a.fact_discloses == std::vector<model::FeatureId>{0, 1});
    CHECK(a.hypothesis_discloses == std::vector<model::FeatureId>{0, 1});
}

TEST_CASE("implies, in-sets, ranges, if and builtins lower to the opcode set") {
    const model::Culture c = build(R"(
argument A "a" {
    fact: (other.age > 60 implies self.age > 60)
        and self.health in { minor, serious }
        and other.age in 18..65
        and (if self.age > 50 then abs(self.age - other.age) else max(1, -self.age)) >= highest(age) / 2
    attacks Seat
})");
    const std::vector<std::string> ops = opcodes(c, c.arguments[1].fact);
    for (const char* wanted :
         {"NOT", "OR", "EQ", "GE", "LE", "SELECT", "ABS", "MAX", "NEG", "DIV", "SUB", "AND"}) {
        CHECK_MESSAGE(std::find(ops.begin(), ops.end(), wanted) != ops.end(), wanted);
    }
    CHECK(model::validate_chunk(c, c.arguments[1].fact).empty());
}

TEST_CASE("motions and hypothesis-less arguments get a constant-true chunk") {
    const model::Culture c = build(R"(
argument A "a" { fact: self.age > other.age  attacks Seat })");
    CHECK(opcodes(c, c.arguments[0].hypothesis) ==
          std::vector<std::string>{"PUSH_CONST", "RETURN"});
    CHECK(c.arguments[0].fact == c.arguments[0].hypothesis);
    CHECK(opcodes(c, c.arguments[1].hypothesis) ==
          std::vector<std::string>{"PUSH_CONST", "RETURN"});
    // The line table is sorted and points into the file.
    REQUIRE_FALSE(c.lines.empty());
    for (std::size_t i = 1; i < c.lines.size(); ++i) {
        CHECK(c.lines[i - 1].code_offset <= c.lines[i].code_offset);
    }
    CHECK(c.chunks[c.arguments[1].fact].location.line == 6);
}
