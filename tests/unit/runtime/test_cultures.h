#pragma once
// Small hand-built cultures for the runtime tests: a bytecode emitter and the paper's Example 1.

#include "culture/model/culture.h"
#include "culture/model/expand.h"
#include "culture/model/opcodes.h"

#include <algorithm>
#include <string>

namespace culture::test {

// Emits one chunk into culture.code, tracking the stack depth for max_stack.
class ChunkWriter {
  public:
    explicit ChunkWriter(model::Culture& c)
        : c_(c), start_(static_cast<std::uint32_t>(c.code.size())) {}

    ChunkWriter& push(std::int32_t v) {
        emit(model::Opcode::PUSH_CONST);
        auto u = static_cast<std::uint32_t>(v);
        for (int i = 0; i < 4; ++i) {
            c_.code.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
        }
        return grow(1);
    }
    ChunkWriter& self(model::FeatureId f) { return load(model::Opcode::LOAD_SELF, f); }
    ChunkWriter& other(model::FeatureId f) { return load(model::Opcode::LOAD_OTHER, f); }
    ChunkWriter& op(model::Opcode o) {
        emit(o);
        return grow(model::kStackEffect[static_cast<std::uint8_t>(o)]);
    }
    model::ChunkId finish(std::string label) {
        op(model::Opcode::RETURN);
        model::Chunk k;
        k.label = std::move(label);
        k.offset = start_;
        k.size = static_cast<std::uint32_t>(c_.code.size()) - start_;
        k.max_stack = static_cast<std::uint32_t>(max_);
        c_.chunks.push_back(k);
        return static_cast<model::ChunkId>(c_.chunks.size() - 1);
    }

  private:
    void emit(model::Opcode o) { c_.code.push_back(static_cast<std::uint8_t>(o)); }
    ChunkWriter& load(model::Opcode o, model::FeatureId f) {
        emit(o);
        c_.code.push_back(static_cast<std::uint8_t>(f));
        c_.code.push_back(static_cast<std::uint8_t>(f >> 8));
        return grow(1);
    }
    ChunkWriter& grow(int delta) {
        depth_ += delta;
        max_ = std::max(max_, depth_);
        return *this;
    }
    model::Culture& c_;
    std::uint32_t start_;
    int depth_ = 0;
    int max_ = 0;
};

inline model::ChunkId always_true(model::Culture& c, std::string label) {
    return ChunkWriter(c).push(1).finish(std::move(label));
}

// self.f > other.f
inline model::ChunkId higher(model::Culture& c, model::FeatureId f, std::string label) {
    return ChunkWriter(c).self(f).other(f).op(model::Opcode::GT).finish(std::move(label));
}

inline model::Feature int_feature(std::string name, model::Value lo, model::Value hi,
                                  std::int32_t cost) {
    model::Feature f;
    f.name = std::move(name);
    f.kind = model::FeatureKind::Int;
    f.min = lo;
    f.max = hi;
    f.cost = cost;
    return f;
}

// The paper's Example 1 (grammar/README.md's seat.culture): Seat; Older attacks Seat;
// WorseHealth attacks Seat and Older. Node ids: Seat 0-1, Older 2-5, WorseHealth 6-9.
inline model::Culture seat_culture() {
    model::Culture c;
    c.name = "seat";
    c.description = "Who gets the priority seat on public transport";
    c.features.push_back(int_feature("age", 0, 120, 2));
    model::Feature health;
    health.name = "health";
    health.kind = model::FeatureKind::Enum;
    health.values = {"healthy", "minor", "chronic", "serious"};
    health.min = 0;
    health.max = 3;
    health.cost = 3;
    c.features.push_back(health);

    model::Argument seat;
    seat.name = "Seat";
    seat.sentence = "I think I should have this seat.";
    seat.motion = true;
    seat.hypothesis = always_true(c, "Seat.hypothesis");
    seat.fact = seat.hypothesis;
    c.arguments.push_back(seat);

    model::Argument older;
    older.name = "Older";
    older.sentence = "I am older than you.";
    older.hypothesis_cost = 2;
    older.fact_cost = 2;
    older.hypothesis = always_true(c, "Older.hypothesis");
    older.fact = higher(c, 0, "Older.fact");
    older.hypothesis_discloses = {0};
    older.fact_discloses = {0};
    c.arguments.push_back(older);

    model::Argument worse;
    worse.name = "WorseHealth";
    worse.sentence = "I have a more serious health condition.";
    worse.hypothesis_cost = 3;
    worse.fact_cost = 3;
    worse.hypothesis =
        ChunkWriter(c).self(1).push(0).op(model::Opcode::GT).finish("WorseHealth.hypothesis");
    worse.fact = higher(c, 1, "WorseHealth.fact");
    worse.hypothesis_discloses = {1};
    worse.fact_discloses = {1};
    c.arguments.push_back(worse);

    c.attacks = {{1, 0}, {2, 0}, {2, 1}};
    model::expand(c);

    c.agents.push_back({"belle", {60, 1}, {}, {}, {}});
    c.agents.push_back({"cadence", {45, 3}, {}, {}, {}});
    return c;
}

// A chain of `arguments` arguments: A0 is the motion, each A(i) attacks A(i-1), each fact is
// `self.age > other.age` and each argument costs 1. Its expansion has 4 * arguments - 2 nodes and
// about 10 attacks per argument: the shape of a long generated culture.
inline model::Culture chain_culture(std::uint32_t arguments) {
    model::Culture c;
    c.name = "chain";
    c.features.push_back(int_feature("age", 0, 120, 1));
    const model::ChunkId yes = always_true(c, "hypothesis");
    const model::ChunkId older = higher(c, 0, "fact");
    for (std::uint32_t i = 0; i < arguments; ++i) {
        model::Argument a;
        // (appended, not "A" + to_string: that trips a false -Wrestrict in g++ 12)
        a.name = std::to_string(i);
        a.name.insert(a.name.begin(), 'A');
        a.sentence = a.name;
        a.motion = i == 0;
        a.hypothesis = yes;
        a.fact = i == 0 ? yes : older;
        if (i > 0) {
            a.hypothesis_cost = 1;
            a.fact_cost = 1;
            a.hypothesis_discloses = {0};
            a.fact_discloses = {0};
            c.attacks.push_back({i, i - 1});
        }
        c.arguments.push_back(std::move(a));
    }
    model::expand(c);
    c.agents.push_back({"older", {60}, {}, {}, {}});
    c.agents.push_back({"younger", {40}, {}, {}, {}});
    return c;
}

} // namespace culture::test
