#include "culture/base/rng.h"
#include "culture/model/disassemble.h"
#include "culture/vm/machine.h"
#include "culture/vm/verdicts.h"
#include "test_cultures.h"

#include <doctest/doctest.h>

using namespace culture;
using model::Opcode;
using vm::Truth;

namespace {

struct Fixture {
    model::Culture c;
    std::vector<model::Value> self{10, 3};
    std::vector<model::Value> other{7, 1};
    std::vector<std::uint8_t> nothing_known{0, 0};
    std::vector<vm::Slot> stack = std::vector<vm::Slot>(16);
    std::vector<std::int64_t> flat = std::vector<std::int64_t>(16);

    Fixture() {
        c.features.push_back(test::int_feature("a", -100, 100, 1));
        c.features.push_back(test::int_feature("b", -100, 100, 1));
    }
    Truth known(model::ChunkId k) {
        return vm::evaluate(c, k, self, vm::OtherView{other, {}}, stack);
    }
    Truth hidden(model::ChunkId k) {
        return vm::evaluate(c, k, self, vm::OtherView{other, nothing_known}, stack);
    }
};

} // namespace

TEST_CASE("arithmetic and comparisons on known values") {
    Fixture f;
    auto k =
        test::ChunkWriter(f.c).self(0).other(0).op(Opcode::SUB).push(3).op(Opcode::EQ).finish("x");
    CHECK(f.known(k) == Truth::True);
    auto m =
        test::ChunkWriter(f.c).self(0).push(3).op(Opcode::MOD).push(1).op(Opcode::EQ).finish("m");
    CHECK(f.known(m) == Truth::True);
    auto d =
        test::ChunkWriter(f.c).push(-7).push(2).op(Opcode::DIV).push(-3).op(Opcode::EQ).finish("d");
    CHECK(f.known(d) == Truth::True);
    auto a = test::ChunkWriter(f.c)
                 .push(-5)
                 .op(Opcode::ABS)
                 .push(4)
                 .op(Opcode::MAX)
                 .push(5)
                 .op(Opcode::EQ)
                 .finish("a");
    CHECK(f.known(a) == Truth::True);
}

TEST_CASE("undisclosed features are unknown and Kleene logic absorbs them") {
    Fixture f;
    auto gt = test::ChunkWriter(f.c).self(0).other(0).op(Opcode::GT).finish("gt");
    CHECK(f.known(gt) == Truth::True);
    CHECK(f.hidden(gt) == Truth::Unknown);
    // false AND unknown = false; true OR unknown = true; true AND unknown = unknown.
    auto and_false =
        test::ChunkWriter(f.c).push(0).self(0).other(0).op(Opcode::GT).op(Opcode::AND).finish("af");
    CHECK(f.hidden(and_false) == Truth::False);
    auto or_true =
        test::ChunkWriter(f.c).self(0).other(0).op(Opcode::GT).push(1).op(Opcode::OR).finish("ot");
    CHECK(f.hidden(or_true) == Truth::True);
    auto and_true = test::ChunkWriter(f.c).push(1).other(1).op(Opcode::AND).finish("at");
    CHECK(f.hidden(and_true) == Truth::Unknown);
    auto not_unknown = test::ChunkWriter(f.c).other(1).op(Opcode::NOT).finish("nu");
    CHECK(f.hidden(not_unknown) == Truth::Unknown);
    // SELECT on an unknown condition is known only when both branches agree.
    auto same = test::ChunkWriter(f.c).other(0).push(4).push(4).op(Opcode::SELECT).finish("s1");
    CHECK(f.hidden(same) == Truth::True);
    auto differ = test::ChunkWriter(f.c).other(0).push(4).push(0).op(Opcode::SELECT).finish("s2");
    CHECK(f.hidden(differ) == Truth::Unknown);
    CHECK(f.known(differ) == Truth::True);
    // Division by zero is unknown even with everything known, and two-valued holds() says false.
    auto div0 = test::ChunkWriter(f.c).push(1).push(0).op(Opcode::DIV).finish("d0");
    CHECK(f.known(div0) == Truth::Unknown);
    CHECK_FALSE(vm::holds(f.c, div0, f.self, f.other, f.flat));
    auto div0_or =
        test::ChunkWriter(f.c).push(1).push(0).op(Opcode::MOD).push(1).op(Opcode::OR).finish("d1");
    CHECK(vm::holds(f.c, div0_or, f.self, f.other, f.flat));
}

TEST_CASE("overflow wraps instead of trapping") {
    Fixture f;
    auto big = test::ChunkWriter(f.c)
                   .push(2147483647)
                   .push(2147483647)
                   .op(Opcode::MUL)
                   .push(2147483647)
                   .op(Opcode::MUL)
                   .push(2147483647)
                   .op(Opcode::MUL)
                   .op(Opcode::NEG)
                   .op(Opcode::ABS)
                   .push(-1)
                   .op(Opcode::DIV)
                   .push(0)
                   .op(Opcode::NE)
                   .finish("big");
    CHECK(f.known(big) != Truth::Unknown);
    vm::holds(f.c, big, f.self, f.other, f.flat);
}

TEST_CASE("the full-information machine agrees with the three-valued one on random programs") {
    Fixture f;
    base::Rng rng(7);
    const Opcode binary[] = {Opcode::ADD, Opcode::SUB, Opcode::MUL, Opcode::DIV, Opcode::MOD,
                             Opcode::MIN, Opcode::MAX, Opcode::EQ,  Opcode::NE,  Opcode::LT,
                             Opcode::LE,  Opcode::GT,  Opcode::GE,  Opcode::AND, Opcode::OR};
    const Opcode unary[] = {Opcode::NEG, Opcode::ABS, Opcode::NOT};
    for (int program = 0; program < 2000; ++program) {
        test::ChunkWriter w(f.c);
        int depth = 0;
        int length = 1 + static_cast<int>(rng.below(12));
        for (int i = 0; i < length || depth != 1; ++i) {
            auto pick = rng.below(10);
            if (depth < 2 || (pick < 4 && depth < 6)) {
                auto src = rng.below(3);
                if (src == 0) {
                    w.push(static_cast<std::int32_t>(rng.between(-3, 3)));
                } else if (src == 1) {
                    w.self(static_cast<model::FeatureId>(rng.below(2)));
                } else {
                    w.other(static_cast<model::FeatureId>(rng.below(2)));
                }
                ++depth;
            } else if (pick < 6) {
                w.op(unary[rng.below(3)]);
            } else if (pick < 8 && depth >= 3) {
                w.op(Opcode::SELECT);
                depth -= 2;
            } else {
                w.op(binary[rng.below(15)]);
                --depth;
            }
        }
        auto k = w.finish("random");
        REQUIRE(model::validate_chunk(f.c, k).empty());
        for (int trial = 0; trial < 4; ++trial) {
            f.self = {static_cast<model::Value>(rng.between(-3, 3)),
                      static_cast<model::Value>(rng.between(-3, 3))};
            f.other = {static_cast<model::Value>(rng.between(-3, 3)),
                       static_cast<model::Value>(rng.between(-3, 3))};
            bool two_valued = vm::holds(f.c, k, f.self, f.other, f.flat);
            CHECK(two_valued == (f.known(k) == Truth::True));
            // Hiding information never flips a known answer.
            Truth partial = f.hidden(k);
            if (partial != Truth::Unknown) {
                CHECK(partial == f.known(k));
            }
        }
    }
}

TEST_CASE("verdict bits follow each node's speaker") {
    model::Culture c = test::seat_culture();
    vm::VerdictEvaluator eval(c);
    // pro = cadence (45, serious), opp = belle (60, minor)
    auto bits = eval.evaluate(c.agents[1].values, c.agents[0].values);
    auto holds = [&](const char* name) { return base::test_bit(bits.data(), *c.find_node(name)); };
    CHECK(holds("Seat.H.pro"));
    CHECK(holds("Older.H.pro"));
    CHECK_FALSE(holds("Older.F.pro"));
    CHECK(holds("Older.F.opp"));
    CHECK(holds("WorseHealth.F.pro"));
    CHECK_FALSE(holds("WorseHealth.F.opp"));
    CHECK(holds("WorseHealth.H.opp"));
}

TEST_CASE("garbage bytecode is either rejected by validate_chunk or runs safely") {
    Fixture f;
    base::Rng rng(99);
    int accepted = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        model::Culture c = f.c;
        // Random instruction sequences with well-formed operands most of the time, ending in
        // RETURN most of the time, plus the odd corrupted byte: enough get through validation.
        const auto start = static_cast<std::uint32_t>(c.code.size());
        std::size_t instructions = 1 + rng.below(8);
        for (std::size_t i = 0; i < instructions; ++i) {
            auto op = static_cast<std::uint8_t>(rng.below(model::kOpcodeCount - 1));
            if (i + 1 == instructions && rng.below(8) != 0) {
                op = static_cast<std::uint8_t>(Opcode::RETURN);
            }
            c.code.push_back(op);
            for (int b = 0; b < model::kOperandBytes[op]; ++b) {
                c.code.push_back(static_cast<std::uint8_t>(b == 0 ? rng.below(3) : 0));
            }
        }
        if (rng.below(10) == 0) {
            c.code[start + rng.below(c.code.size() - start)] =
                static_cast<std::uint8_t>(rng.next());
        }
        model::Chunk k{"garbage",
                       start,
                       static_cast<std::uint32_t>(c.code.size()) - start,
                       static_cast<std::uint32_t>(1 + rng.below(6)),
                       {}};
        c.chunks.push_back(k);
        auto id = static_cast<model::ChunkId>(c.chunks.size() - 1);
        if (!model::validate_chunk(c, id).empty()) {
            continue;
        }
        ++accepted;
        std::vector<vm::Slot> stack(c.chunks[id].max_stack);
        std::vector<std::int64_t> flat(c.chunks[id].max_stack);
        Truth full = vm::evaluate(c, id, f.self, vm::OtherView{f.other, {}}, stack);
        CHECK(vm::holds(c, id, f.self, f.other, flat) == (full == Truth::True));
        vm::evaluate(c, id, f.self, vm::OtherView{f.other, f.nothing_known}, stack);
    }
    CHECK(accepted > 50);
}
