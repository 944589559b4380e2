#pragma once
// The strategies that come with the runtime, in registry order.

#include "culture/dialogue/strategy.h"

#include <string>
#include <vector>

namespace culture::dialogue {

struct BuiltinStrategy {
    std::string name;
    std::string description;
    StrategyFactory factory;
};

std::vector<BuiltinStrategy> builtin_strategies();

} // namespace culture::dialogue
