#include "culture/vm/verdicts.h"

#include "culture/vm/machine.h"

#include <algorithm>

namespace culture::vm {

VerdictEvaluator::VerdictEvaluator(const model::Culture& culture)
    : culture_(&culture), words_(words_for(culture.nodes.size())), stack_(max_stack(culture)) {
    chunk_of_node_.reserve(culture.nodes.size());
    for (model::NodeId n = 0; n < culture.nodes.size(); ++n) {
        chunk_of_node_.push_back(culture.node_chunk(n));
    }
}

void VerdictEvaluator::evaluate(std::span<const model::Value> pro,
                                std::span<const model::Value> opp, std::span<Word> out) {
    std::fill(out.begin(), out.begin() + words_, Word{0});
    const auto& nodes = culture_->nodes;
    for (model::NodeId n = 0; n < nodes.size(); ++n) {
        bool pro_speaks = nodes[n].role == model::Role::Pro;
        if (holds(*culture_, chunk_of_node_[n], pro_speaks ? pro : opp, pro_speaks ? opp : pro,
                  stack_)) {
            set_bit(out.data(), n);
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
