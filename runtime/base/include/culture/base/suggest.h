#pragma once
// "did you mean `left_turn`?": the closest known name to a misspelt one, as rustc suggests.
// One definition for every place that names things: the compiler's diagnostics (unknown
// feature, argument, template), the driver (a mistyped subcommand), the strategy registry.

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace culture::base {

namespace suggest_detail {

inline char fold(char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

// Optimal string alignment distance (Damerau-Levenshtein without repeated edits of a span).
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::size_t> before(m + 1), previous(m + 1), current(m + 1);
    for (std::size_t j = 0; j <= m; ++j) {
        previous[j] = j;
    }
    for (std::size_t i = 1; i <= n; ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = fold(a[i - 1]) == fold(b[j - 1]) ? 0 : 1;
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
            if (i > 1 && j > 1 && fold(a[i - 1]) == fold(b[j - 2]) &&
                fold(a[i - 2]) == fold(b[j - 1])) {
                current[j] = std::min(current[j], before[j - 2] + 1);
            }
        }
        before.swap(previous);
        previous.swap(current);
    }
    return previous[m];
}

inline bool is_prefix(std::string_view prefix, std::string_view of) {
    if (prefix.size() > of.size()) {
        return false;
    }
    for (std::size_t i = 0; i < prefix.size(); ++i) {
        if (fold(prefix[i]) != fold(of[i])) {
            return false;
        }
    }
    return true;
}

} // namespace suggest_detail

// The candidate nearest to `wanted` by edit distance (insertions, deletions, substitutions and
// swaps of neighbours, case-insensitive), when it is near enough to be a likely typo: at most a
// third of the longer name's length, or a prefix of at least three characters ("left" for
// "left_turn"). Ties go to the earliest candidate, so the answer is deterministic.
inline std::optional<std::string> closest_name(std::string_view wanted,
                                               const std::vector<std::string>& candidates) {
    using namespace suggest_detail;
    // Very long names cost quadratic time to compare and are never typos of each other.
    constexpr std::size_t kLongest = 64;
    if (wanted.empty() || wanted.size() > kLongest) {
        return std::nullopt;
    }
    std::optional<std::string> best;
    std::size_t best_distance = 0;
    for (const std::string& c : candidates) {
        if (c == wanted || c.size() > kLongest) {
            continue;
        }
        std::size_t d = edit_distance(wanted, c);
        const std::size_t longer = std::max(wanted.size(), c.size());
        const bool near = d * 3 <= longer && d > 0;
        const bool prefix = wanted.size() >= 3 && (is_prefix(wanted, c) || is_prefix(c, wanted));
        if (!near && !prefix) {
            continue;
        }
        if (!near) {
            d = longer; // a prefix match ranks after every real near miss
        }
        if (!best || d < best_distance) {
            best = c;
            best_distance = d;
        }
    }
    return best;
}

// "; did you mean `X`?" or an empty string: ready to append to a message.
inline std::string did_you_mean(std::string_view wanted,
                                const std::vector<std::string>& candidates) {
    const std::optional<std::string> best = closest_name(wanted, candidates);
    return best ? "; did you mean `" + *best + "`?" : std::string{};
}

} // namespace culture::base
