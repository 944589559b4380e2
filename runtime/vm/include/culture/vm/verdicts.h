#pragma once
// Verifier bitsets of one ordered pair under full information: bit n is set iff node n's
// verifier holds with self = the agent playing the node's role and other = its adversary. The
// fast dialogue path reads legality from these bits instead of running bytecode per move.

#include "culture/base/bitset.h"
#include "culture/model/culture.h"

#include <span>
#include <vector>

namespace culture::vm {

using base::Word;

// Holds a scratch stack: use one evaluator per thread.
class VerdictEvaluator {
  public:
    explicit VerdictEvaluator(const model::Culture& culture);

    std::uint32_t words() const { return words_; }

    // Fills out[0, words()) for the pair (pro, opp). No allocation.
    void evaluate(std::span<const model::Value> pro, std::span<const model::Value> opp,
                  std::span<Word> out);
    std::vector<Word> evaluate(std::span<const model::Value> pro,
                               std::span<const model::Value> opp);

  private:
    const model::Culture* culture_;
    std::uint32_t words_;
    // Nodes whose verifier reads some feature, with their chunks; the others are constant and
    // folded into constant_bits_ once per culture.
    std::vector<model::NodeId> varying_nodes_;
    std::vector<model::ChunkId> varying_chunks_;
    std::vector<Word> constant_bits_;
    std::vector<std::int64_t> stack_;
};

} // namespace culture::vm
