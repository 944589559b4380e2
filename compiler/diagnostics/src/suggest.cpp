#include "culture/diagnostics/suggest.h"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>

namespace culture::diagnostics {

namespace {

char fold(char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

// Optimal string alignment distance (Damerau-Levenshtein without repeated edits of a span).
std::size_t edit_distance(std::string_view a, std::string_view b) {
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

bool is_prefix(std::string_view prefix, std::string_view of) {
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

} // namespace

std::optional<std::string> closest_name(std::string_view wanted,
                                        const std::vector<std::string>& candidates) {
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

std::string did_you_mean(std::string_view wanted, const std::vector<std::string>& candidates) {
    const std::optional<std::string> best = closest_name(wanted, candidates);
    return best ? fmt::format("; did you mean `{}`?", *best) : std::string{};
}

} // namespace culture::diagnostics
