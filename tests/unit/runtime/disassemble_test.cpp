#include "culture/model/disassemble.h"
#include "culture/model/opcodes.h"
#include "test_cultures.h"

#include <doctest/doctest.h>

using namespace culture;
using model::Opcode;

TEST_CASE("opcode numbers are pinned (changing them must bump kFormatVersion)") {
    CHECK(model::kFormatVersion == 5);
    CHECK(model::kOpcodeCount == 23);
    CHECK(static_cast<int>(Opcode::PUSH_CONST) == 0);
    CHECK(static_cast<int>(Opcode::LOAD_SELF) == 1);
    CHECK(static_cast<int>(Opcode::LOAD_OTHER) == 2);
    CHECK(static_cast<int>(Opcode::ADD) == 3);
    CHECK(static_cast<int>(Opcode::DIV) == 6);
    CHECK(static_cast<int>(Opcode::NEG) == 8);
    CHECK(static_cast<int>(Opcode::EQ) == 12);
    CHECK(static_cast<int>(Opcode::GE) == 17);
    CHECK(static_cast<int>(Opcode::NOT) == 18);
    CHECK(static_cast<int>(Opcode::AND) == 19);
    CHECK(static_cast<int>(Opcode::SELECT) == 21);
    CHECK(static_cast<int>(Opcode::RETURN) == 22);
}

TEST_CASE("disassembly names features, notes source lines and numbers chunks from 1") {
    model::Culture c = test::seat_culture();
    c.lines.push_back({c.chunks[c.arguments[1].fact].offset, {8, 11}});
    std::string text = model::disassemble(c, c.arguments[1].fact);
    CHECK(text == "chunk 3 'Older.fact' (size 8, max_stack 2)\n"
                  "  0000  LOAD_SELF   age                 ; line 8\n"
                  "  0003  LOAD_OTHER  age\n"
                  "  0006  GT\n"
                  "  0007  RETURN\n");
    CHECK(model::disassemble(c, 0) == "chunk 1 'Seat.hypothesis' (size 6, max_stack 1)\n"
                                      "  0000  PUSH_CONST  1\n"
                                      "  0005  RETURN\n");
    CHECK(model::disassemble_all(c).find("chunk 4 'WorseHealth.hypothesis'") != std::string::npos);
}

TEST_CASE("validate_chunk accepts well-formed chunks and names what is wrong") {
    model::Culture c = test::seat_culture();
    for (model::ChunkId k = 0; k < c.chunks.size(); ++k) {
        CHECK(model::validate_chunk(c, k).empty());
    }
    CHECK(model::validate_chunk(c, 99).find("no chunk 99") != std::string::npos);

    auto broken = [&](std::vector<std::uint8_t> code, std::uint32_t max_stack) {
        model::Culture d = test::seat_culture();
        d.chunks.push_back({"bad",
                            static_cast<std::uint32_t>(d.code.size()),
                            static_cast<std::uint32_t>(code.size()),
                            max_stack,
                            {}});
        d.code.insert(d.code.end(), code.begin(), code.end());
        return model::validate_chunk(d, static_cast<model::ChunkId>(d.chunks.size() - 1));
    };
    auto op = [](Opcode o) { return static_cast<std::uint8_t>(o); };
    CHECK(broken({op(Opcode::RETURN)}, 1).find("underflows") != std::string::npos);
    CHECK(broken({op(Opcode::LOAD_SELF), 0, 0}, 1).find("does not end in RETURN") !=
          std::string::npos);
    CHECK(broken({op(Opcode::LOAD_SELF), 9, 0, op(Opcode::RETURN)}, 1).find("feature 9") !=
          std::string::npos);
    CHECK(broken({200}, 1).find("unknown opcode 200") != std::string::npos);
    CHECK(broken({op(Opcode::PUSH_CONST), 1, 2}, 1).find("past the chunk end") !=
          std::string::npos);
    CHECK(broken({op(Opcode::LOAD_SELF), 0, 0, op(Opcode::LOAD_SELF), 0, 0, op(Opcode::RETURN)}, 2)
              .find("depth 2") != std::string::npos);
    CHECK(broken({op(Opcode::LOAD_SELF), 0, 0, op(Opcode::LOAD_SELF), 0, 0, op(Opcode::GT),
                  op(Opcode::RETURN)},
                 1)
              .find("above its max_stack 1") != std::string::npos);
    CHECK(broken({op(Opcode::LOAD_SELF), 0, 0, op(Opcode::RETURN), op(Opcode::RETURN)}, 1)
              .find("RETURN before the chunk end") != std::string::npos);
    CHECK(broken({}, 1).find("empty") != std::string::npos);
    CHECK(broken({op(Opcode::PUSH_CONST), 1, 0, 0, 0, op(Opcode::RETURN)}, 4000000000U)
              .find("claims max_stack 4000000000") != std::string::npos);
}
