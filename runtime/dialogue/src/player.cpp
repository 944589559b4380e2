#include "culture/dialogue/player.h"

#include <charconv>
#include <fmt/format.h>

namespace culture::dialogue {

Player make_player(const model::Agent& agent, std::int32_t budget, const Strategy* strategy) {
    return Player{agent.name, agent.values, budget, strategy};
}

std::variant<std::int32_t, std::string> parse_budget(std::string_view text) {
    if (text == "unlimited" || text == "inf") {
        return kUnlimitedBudget;
    }
    if (text.empty()) {
        return std::string("the budget is empty (give an integer >= 0 or `unlimited`)");
    }
    std::int64_t value = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ptr != end || (ec != std::errc{} && ec != std::errc::result_out_of_range)) {
        return fmt::format("budget '{}' is not a number (give an integer >= 0 or `unlimited`)",
                           text);
    }
    if (ec == std::errc{} && value < 0) {
        return fmt::format("budget {} is negative (a privacy budget is >= 0)", value);
    }
    if (ec != std::errc{} || value > model::kMaxBudget) {
        return fmt::format("budget {} is too large: at most {} (write `unlimited` for no limit)",
                           text, model::kMaxBudget);
    }
    return static_cast<std::int32_t>(value);
}

} // namespace culture::dialogue
