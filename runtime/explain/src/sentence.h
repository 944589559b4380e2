#pragma once
// Small text helpers shared by the explanation sources (not part of the public API).

#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>

namespace culture::explain::detail {

// A sentence without its final full stop and trailing spaces: callers add their own ending.
inline std::string_view strip_full_stop(std::string_view s) {
    while (!s.empty() && (s.back() == '.' || s.back() == ' ')) {
        s.remove_suffix(1);
    }
    return s;
}

// "Intensive" -> "intensive" inside a sentence (after "Perhaps", or after "; "): a capitalised
// word that is not "I" and not an acronym. Sentences of a culture are generic norms, so a
// leading proper noun is rare.
inline bool lower_inside_sentence(std::string_view word) {
    if (word.size() < 2 || word == "I" || word.substr(0, 2) == "I'" || word.substr(0, 2) == "I ") {
        return false;
    }
    const std::string_view first = word.substr(0, word.find(' '));
    return std::isupper(static_cast<unsigned char>(first[0])) != 0 &&
           std::none_of(first.begin() + 1, first.end(),
                        [](char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; });
}

// A sentence as part of another: without its full stop, its first word lower-cased unless it
// is "I" or an acronym ("My siren is on." -> "my siren is on").
inline std::string inside_sentence(std::string_view sentence) {
    std::string out(strip_full_stop(sentence));
    if (lower_inside_sentence(out)) {
        out[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(out[0])));
    }
    return out;
}

} // namespace culture::explain::detail
