#pragma once
// What the dialogues decided, pair by pair: the only thing the simulator knows of a culture.
// Pairs are unordered, (a, b) with a < b, indexed by pair_index; side 0 is boat a, side 1 boat b.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace culture::sim {

struct PairVerdict {
    std::uint8_t winner = 0;    // side that won the dialogue (got right of way)
    std::uint8_t objective = 0; // side omega (full information) gives right of way to
    bool conceded = false;      // the loser still had reasons it could not afford: agree to
                                // disagree (the Subjective run's loser does not give way)
    double spent_share = 0.0;   // z / 2g in [0, 1]: both boats' spending over both budgets
};

// Index of the pair (a, b), a < b < boats, in a vector of boats (boats - 1) / 2 entries.
constexpr std::size_t pair_index(std::uint32_t a, std::uint32_t b, std::uint32_t boats) {
    return std::size_t{a} * (2 * std::size_t{boats} - a - 1) / 2 + (b - a - 1);
}
constexpr std::size_t pair_count(std::uint32_t boats) {
    return std::size_t{boats} * (boats - 1) / 2;
}

using Verdicts = std::vector<PairVerdict>; // by pair_index

} // namespace culture::sim
