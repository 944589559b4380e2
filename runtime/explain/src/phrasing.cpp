// Turning the culture's sentences into the phrases of an explanation.

#include "culture/explain/explain.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>

namespace culture::explain {

namespace {

bool starts_with(std::string_view s, std::string_view prefix) {
    return s.substr(0, prefix.size()) == prefix;
}

std::string_view strip_full_stop(std::string_view s) {
    while (!s.empty() && (s.back() == '.' || s.back() == ' ')) {
        s.remove_suffix(1);
    }
    return s;
}

// "outranks" -> "outrank", "carries" -> "carry", "reaches" -> "reach"; nullopt for a word that
// does not look like a verb in the third person singular.
std::optional<std::string> verb_base(std::string_view word) {
    constexpr std::array<std::string_view, 14> not_verbs{
        "this", "its",  "his",  "hers",   "yours",   "ours",      "theirs",
        "less", "plus", "thus", "always", "perhaps", "sometimes", "towards"};
    if (word.size() < 4 || word.back() != 's' || word.find_first_of("'()") != std::string::npos ||
        std::isupper(static_cast<unsigned char>(word.front())) != 0) {
        return std::nullopt;
    }
    for (std::string_view w : not_verbs) {
        if (word == w) {
            return std::nullopt;
        }
    }
    auto ends = [&](std::string_view tail) {
        return word.size() > tail.size() && word.substr(word.size() - tail.size()) == tail;
    };
    if (ends("ss") || ends("us") || ends("is")) {
        return std::nullopt;
    }
    if (ends("ies")) {
        return std::string(word.substr(0, word.size() - 3)) + "y";
    }
    for (std::string_view tail : {"ches", "shes", "sses", "xes", "zes"}) {
        if (ends(tail)) {
            return std::string(word.substr(0, word.size() - 2));
        }
    }
    return std::string(word.substr(0, word.size() - 1));
}

} // namespace

std::string as_hypothesis(std::string_view sentence) {
    const std::string_view s = strip_full_stop(sentence);
    // The speaker's own claims first: "I am", "I'm", "I have", then any "I <verb>".
    constexpr std::array<std::pair<std::string_view, std::string_view>, 4> openings{{
        {"I am ", "I may be "},
        {"I'm ", "I may be "},
        {"I have ", "I may have "},
        {"I've ", "I may have "},
    }};
    for (const auto& [from, to] : openings) {
        if (starts_with(s, from)) {
            return std::string(to) + std::string(s.substr(from.size()));
        }
    }
    if (starts_with(s, "I ") && !starts_with(s, "I may ")) {
        return "I may " + std::string(s.substr(2));
    }
    // "My vessel is older" -> "My vessel may be older": the first auxiliary verb.
    constexpr std::array<std::pair<std::string_view, std::string_view>, 8> auxiliaries{{
        {" is ", " may be "},
        {" are ", " may be "},
        {" has ", " may have "},
        {" have ", " may have "},
        {" was ", " may have been "},
        {" were ", " may have been "},
        {" will ", " may "},
        {" must ", " may have to "},
    }};
    std::size_t best = std::string_view::npos;
    std::size_t which = 0;
    for (std::size_t i = 0; i < auxiliaries.size(); ++i) {
        const std::size_t at = s.find(auxiliaries[i].first);
        if (at < best) {
            best = at;
            which = i;
        }
    }
    if (best != std::string_view::npos) {
        const auto& [from, to] = auxiliaries[which];
        return std::string(s.substr(0, best)) + std::string(to) +
               std::string(s.substr(best + from.size()));
    }
    // "My officer outranks yours" -> "My officer may outrank yours": the first word that looks
    // like a verb in the third person (ends in a single s), after the first word.
    std::size_t start = s.find(' ');
    while (start != std::string_view::npos) {
        const std::size_t begin = start + 1;
        const std::size_t stop = std::min(s.find(' ', begin), s.size());
        const std::string_view word = s.substr(begin, stop - begin);
        if (std::optional<std::string> base = verb_base(word)) {
            return std::string(s.substr(0, begin)) + "may " + *base + std::string(s.substr(stop));
        }
        start = s.find(' ', begin);
    }
    std::string rest(s);
    if (!rest.empty() && !starts_with(rest, "I ")) {
        rest[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(rest[0])));
    }
    return "Perhaps " + rest;
}

std::string argument_phrase(std::string_view name) {
    std::string out;
    for (std::size_t i = 0; i < name.size(); ++i) {
        const char c = name[i];
        if (c == '_') {
            out += ' ';
            continue;
        }
        const bool upper = std::isupper(static_cast<unsigned char>(c)) != 0;
        if (upper && i > 0 && !out.empty() && out.back() != ' ') {
            out += ' ';
        }
        out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return out;
}

std::string display_name(std::string_view agent_name) {
    std::string out(agent_name);
    if (!out.empty()) {
        out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
    }
    return out;
}

} // namespace culture::explain
