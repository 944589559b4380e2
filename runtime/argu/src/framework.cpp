#include "culture/argu/framework.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace culture::argu {

Framework::Framework(std::uint32_t size, std::span<const Attack> attacks) : size_(size) {
    std::vector<Attack> sorted(attacks.begin(), attacks.end());
    for (const Attack& a : sorted) {
        if (a.attacker >= size || a.target >= size) {
            throw std::invalid_argument("attack (" + std::to_string(a.attacker) + ", " +
                                        std::to_string(a.target) +
                                        ") names an argument >= " + std::to_string(size));
        }
    }
    auto by_attacker = [](const Attack& x, const Attack& y) {
        return x.attacker != y.attacker ? x.attacker < y.attacker : x.target < y.target;
    };
    std::sort(sorted.begin(), sorted.end(), by_attacker);
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());

    in_begin_.assign(size_t{size} + 1, 0);
    out_begin_.assign(size_t{size} + 1, 0);
    self_attacking_.resize(size);
    for (const Attack& a : sorted) {
        ++out_begin_[a.attacker + 1];
        ++in_begin_[a.target + 1];
        if (a.attacker == a.target) {
            self_attacking_.set(a.attacker);
        }
    }
    for (std::uint32_t x = 0; x < size; ++x) {
        out_begin_[x + 1] += out_begin_[x];
        in_begin_[x + 1] += in_begin_[x];
    }
    targets_.resize(sorted.size());
    attackers_.resize(sorted.size());
    std::vector<std::uint32_t> fill(in_begin_.begin(), in_begin_.end() - 1);
    for (std::size_t k = 0; k < sorted.size(); ++k) {
        targets_[k] = sorted[k].target; // sorted by attacker, so out-lists come out in place
        attackers_[fill[sorted[k].target]++] = sorted[k].attacker; // ascending attacker
    }
}

bool Framework::attacks(NodeId attacker, NodeId target) const {
    auto list = targets(attacker);
    return std::binary_search(list.begin(), list.end(), target);
}

std::vector<Attack> Framework::attack_list() const {
    std::vector<Attack> out;
    out.reserve(targets_.size());
    for (NodeId x = 0; x < size_; ++x) {
        for (NodeId t : targets(x)) {
            out.push_back({x, t});
        }
    }
    return out;
}

} // namespace culture::argu
