// libFuzzer target for the .cbin loader and everything a loaded culture reaches in the runtime:
// deserialize must return a LoadError on bad input, never crash; and a culture it accepts must
// be safe to disassemble, to expand into dialogue tables and to play with its sample agents on
// both dialogue paths (which must agree).
//
// The input is a .cbin without its checksum: the target appends the right one, so that the
// fuzzer explores the structural validation behind it rather than only the checksum test
// (which refuses every mutated file). tests/unit/runtime/serialize_test.cpp covers that test.

#include "culture/dialogue/dialogue.h"
#include "culture/dialogue/fast.h"
#include "culture/model/disassemble.h"
#include "culture/model/serialize.h"
#include "culture/vm/verdicts.h"

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <vector>
#include <xxhash.h>

using namespace culture;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> bytes(data, data + size);
    const std::uint64_t checksum = XXH64(bytes.data(), bytes.size(), 0);
    for (int i = 0; i < 8; ++i) {
        bytes.push_back(static_cast<std::uint8_t>(checksum >> (8 * i)));
    }
    auto loaded = model::deserialize(bytes);
    auto* c = std::get_if<model::Culture>(&loaded);
    if (c == nullptr) {
        return 0;
    }
    (void)model::disassemble_all(*c);
    if (c->agents.size() < 2 || c->nodes.size() > 4096) {
        return 0;
    }
    try {
        dialogue::DialogueTables tables(*c);
        dialogue::FastDialogue fast(tables);
        vm::VerdictEvaluator verdicts(*c);
        auto bits = verdicts.evaluate(c->agents[0].values, c->agents[1].values);
        for (const char* name : {"random", "defensive", "cornering", "prudent"}) {
            auto s = dialogue::make_strategy(name, tables);
            for (std::int32_t budget : {0, 7, dialogue::kUnlimitedBudget}) {
                dialogue::FastResult r = fast.play(bits, {budget, budget}, *s, *s, 1,
                                                   {c->agents[0].values, c->agents[1].values});
                dialogue::DialogueConfig config;
                config.seed = 1;
                config.objective = false;
                dialogue::Dialogue d(tables, dialogue::make_player(c->agents[0], budget, s.get()),
                                     dialogue::make_player(c->agents[1], budget, s.get()), config);
                d.run();
                if (d.outcome().winner != r.winner || d.moves().size() != r.moves) {
                    std::abort(); // the two dialogue paths disagree
                }
            }
        }
    } catch (const std::invalid_argument&) {
        // A culture without a motion, or with a negative cost: refused with a message.
    }
    return 0;
}
