// The checks of a loaded culture beyond ids and lengths (serialize_reader.h): what the runtime
// relies on and a file crafted with a valid checksum could break.

#include "culture/model/expand.h"
#include "culture/model/opcodes.h"
#include "serialize_reader.h"

#include <algorithm>
#include <fmt/format.h>

namespace culture::model::detail {

namespace {

// The features a chunk loads, ascending; `other_too` says whether any load reads the adversary.
std::vector<FeatureId> chunk_reads(const Culture& c, ChunkId id, bool& other_too) {
    std::vector<FeatureId> out;
    other_too = false;
    const Chunk& k = c.chunks[id];
    for (std::size_t pc = k.offset; pc < std::size_t{k.offset} + k.size;) {
        auto op = static_cast<Opcode>(c.code[pc]);
        if (op == Opcode::LOAD_SELF || op == Opcode::LOAD_OTHER) {
            out.push_back(static_cast<FeatureId>(c.code[pc + 1] | (c.code[pc + 2] << 8)));
            other_too = other_too || op == Opcode::LOAD_OTHER;
        }
        pc += 1U + std::size_t{kOperandBytes[c.code[pc]]};
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

bool covers(const std::vector<FeatureId>& big, const std::vector<FeatureId>& small) {
    return std::includes(big.begin(), big.end(), small.begin(), small.end());
}

} // namespace

// The disclosure rule that makes the knowledge-based dialogue and the full-information one
// agree (culture.h, Argument::hypothesis_discloses): a hypothesis reads only its speaker, and
// uttering a form discloses at least every feature its verifiers read.
void check_disclosure(const Reader& r, std::size_t at, const Culture& c, const Argument& a) {
    bool other_too = false;
    std::vector<FeatureId> hypothesis = chunk_reads(c, a.hypothesis, other_too);
    if (other_too) {
        r.fail_at(at, fmt::format("argument '{}': the hypothesis verifier reads `other`", a.name));
    }
    if (a.motion) {
        return;
    }
    std::vector<FeatureId> fact = chunk_reads(c, a.fact, other_too);
    if (!covers(a.fact_discloses, fact)) {
        r.fail_at(at, fmt::format("argument '{}': fact_discloses misses a feature the fact "
                                  "verifier reads",
                                  a.name));
    }
    if (!covers(a.hypothesis_discloses, fact) || !covers(a.hypothesis_discloses, hypothesis)) {
        r.fail_at(at, fmt::format("argument '{}': hypothesis_discloses misses a feature its "
                                  "verifiers read",
                                  a.name));
    }
}

// Spending is counted in int32: whatever a dialogue can spend in total must fit.
void check_cost_totals(const Reader& r, const Culture& c) {
    std::int64_t nodes = 0;
    for (const Argument& a : c.arguments) {
        nodes += spendable_cost(a.hypothesis_cost, a.fact_cost, a.motion);
    }
    std::int64_t features = 0;
    for (const Feature& f : c.features) {
        features += f.cost;
    }
    if (nodes > kMaxTotalCost || features > kMaxTotalCost) {
        r.fail("the privacy costs add up to more than 2^31 - 1");
    }
}

// The runtime trusts node_attacks to be the alteroceptive expansion of the base attacks.
void check_expansion(const Reader& r, std::size_t at, const Culture& c) {
    Culture expanded;
    expanded.arguments = c.arguments;
    expanded.attacks = c.attacks;
    expand(expanded);
    std::vector<Attack> loaded = c.node_attacks;
    auto key = [](const Attack& x) { return std::pair{x.attacker, x.target}; };
    std::sort(loaded.begin(), loaded.end(),
              [&](const Attack& x, const Attack& y) { return key(x) < key(y); });
    if (loaded != expanded.node_attacks) {
        r.fail_at(at, fmt::format("the {} node attacks are not the expansion of the {} argument "
                                  "attacks ({} expected)",
                                  c.node_attacks.size(), c.attacks.size(),
                                  expanded.node_attacks.size()));
    }
}

} // namespace culture::model::detail
