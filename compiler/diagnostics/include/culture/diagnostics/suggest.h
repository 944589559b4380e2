#pragma once
// "did you mean `left_turn`?": the closest known name to a misspelt one, as rustc suggests.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace culture::diagnostics {

// The candidate nearest to `wanted` by edit distance (insertions, deletions, substitutions and
// swaps of neighbours, case-insensitive), when it is near enough to be a likely typo: at most a
// third of the longer name's length, or a prefix of at least three characters ("left" for
// "left_turn"). Ties go to the earliest candidate, so the answer is deterministic.
std::optional<std::string> closest_name(std::string_view wanted,
                                        const std::vector<std::string>& candidates);

// "; did you mean `X`?" or an empty string: ready to append to a message.
std::string did_you_mean(std::string_view wanted, const std::vector<std::string>& candidates);

} // namespace culture::diagnostics
