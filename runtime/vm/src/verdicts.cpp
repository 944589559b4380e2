#include "culture/vm/verdicts.h"

#include "culture/model/opcodes.h"
#include "culture/vm/machine.h"

#include <algorithm>

namespace culture::vm {

namespace {

// True if the chunk loads no feature, so its result is the same for every pair.
bool reads_nothing(const model::Culture& c, model::ChunkId id) {
    const model::Chunk& k = c.chunks[id];
    for (std::size_t pc = k.offset; pc < std::size_t{k.offset} + k.size;) {
        auto op = static_cast<model::Opcode>(c.code[pc]);
        if (op == model::Opcode::LOAD_SELF || op == model::Opcode::LOAD_OTHER) {
            return false;
        }
        pc += 1U + std::size_t{model::kOperandBytes[c.code[pc]]};
    }
    return true;
}

} // namespace

VerdictEvaluator::VerdictEvaluator(const model::Culture& culture)
    : culture_(&culture), words_(base::words_for(culture.nodes.size())), constant_bits_(words_, 0),
      stack_(max_stack(culture)) {
    for (model::NodeId n = 0; n < culture.nodes.size(); ++n) {
        model::ChunkId chunk = culture.node_chunk(n);
        if (reads_nothing(culture, chunk)) {
            if (holds(culture, chunk, {}, {}, stack_)) {
                base::set_bit(constant_bits_.data(), n);
            }
        } else {
            varying_nodes_.push_back(n);
            varying_chunks_.push_back(chunk);
        }
    }
}

void VerdictEvaluator::evaluate(std::span<const model::Value> pro,
                                std::span<const model::Value> opp, std::span<Word> out) {
    std::copy(constant_bits_.begin(), constant_bits_.end(), out.begin());
    const auto& nodes = culture_->nodes;
    for (std::size_t i = 0; i < varying_nodes_.size(); ++i) {
        const model::NodeId n = varying_nodes_[i];
        const bool pro_speaks = nodes[n].role == model::Role::Pro;
        if (holds(*culture_, varying_chunks_[i], pro_speaks ? pro : opp, pro_speaks ? opp : pro,
                  stack_)) {
            base::set_bit(out.data(), n);
        }
    }
}

std::vector<Word> VerdictEvaluator::evaluate(std::span<const model::Value> pro,
                                             std::span<const model::Value> opp) {
    std::vector<Word> out(words_);
    evaluate(pro, opp, out);
    return out;
}

} // namespace culture::vm
