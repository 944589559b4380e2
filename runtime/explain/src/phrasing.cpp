// Turning the culture's sentences into the phrases of an explanation.

#include "culture/explain/explain.h"

#include <array>
#include <cctype>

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
    // "My vessel is older" -> "My vessel may be older": the first verb of being or having.
    constexpr std::array<std::pair<std::string_view, std::string_view>, 3> verbs{{
        {" is ", " may be "},
        {" are ", " may be "},
        {" has ", " may have "},
    }};
    for (const auto& [from, to] : verbs) {
        const std::size_t at = s.find(from);
        if (at != std::string_view::npos) {
            return std::string(s.substr(0, at)) + std::string(to) +
                   std::string(s.substr(at + from.size()));
        }
    }
    return "Perhaps: " + std::string(s);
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
