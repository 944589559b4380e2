// Names and values in the words of an explanation: labels, units, display names, plurals.
// Hypotheses are in hypothesis.cpp.

#include "culture/explain/explain.h"
#include "culture/explain/values.h"
#include "sentence.h"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <vector>

namespace culture::explain {

std::string argument_phrase(std::string_view name) {
    // Words split at '_' and at lower-to-upper changes; an acronym ("ICU", "VIP") stays whole
    // and upper-case, any other word is lower-cased: "ICUBed" -> "ICU bed".
    std::vector<std::string> words(1);
    auto upper = [&](std::size_t i) {
        return i < name.size() && std::isupper(static_cast<unsigned char>(name[i])) != 0;
    };
    auto lower = [&](std::size_t i) {
        return i < name.size() && std::islower(static_cast<unsigned char>(name[i])) != 0;
    };
    for (std::size_t i = 0; i < name.size(); ++i) {
        if (name[i] == '_') {
            words.emplace_back();
            continue;
        }
        const bool boundary = upper(i) && i > 0 && (lower(i - 1) || (upper(i - 1) && lower(i + 1)));
        if (boundary && !words.back().empty()) {
            words.emplace_back();
        }
        words.back() += name[i];
    }
    std::string out;
    for (std::string& w : words) {
        if (w.empty()) {
            continue;
        }
        const bool acronym = w.size() > 1 && std::all_of(w.begin(), w.end(), [](char c) {
                                 return std::isupper(static_cast<unsigned char>(c)) != 0 ||
                                        std::isdigit(static_cast<unsigned char>(c)) != 0;
                             });
        if (!acronym) {
            for (char& c : w) {
                c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            }
        }
        out += out.empty() ? "" : " ";
        out += w;
    }
    return out;
}

std::string display_name(std::string_view agent_name) {
    std::string out(agent_name);
    std::replace(out.begin(), out.end(), '_', ' ');
    if (!out.empty()) {
        out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
    }
    return out;
}

std::string display_name(const model::Agent& agent) {
    return agent.display_name.empty() ? display_name(agent.name) : agent.display_name;
}

std::string hypothesis_sentence(const model::Argument& argument) {
    if (!argument.hypothesis_sentence.empty()) {
        std::string_view s = argument.hypothesis_sentence;
        while (!s.empty() && (s.back() == '.' || s.back() == ' ')) {
            s.remove_suffix(1);
        }
        return std::string(s);
    }
    return as_hypothesis(argument.sentence);
}

std::string feature_label(const model::Feature& feature) {
    return feature.label.empty() ? argument_phrase(feature.name) : feature.label;
}

std::string value_phrase(const model::Culture& culture, model::FeatureId feature,
                         model::Value value) {
    const model::Feature& f = culture.features.at(feature);
    if (f.kind == model::FeatureKind::Bool) {
        return value != 0 ? "yes" : "no";
    }
    std::string text = format_value(culture, feature, value);
    if (f.kind == model::FeatureKind::Enum) {
        std::replace(text.begin(), text.end(), '_', ' ');
    }
    if (!f.unit.empty()) {
        text += " " + ((value == 1 || value == -1) ? f.unit : f.unit_plural);
    }
    return text;
}

namespace {

bool plain_word(std::string_view w) {
    return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) {
        return std::islower(static_cast<unsigned char>(c)) != 0;
    });
}

bool singular(std::string_view w) {
    return w.back() != 's' || w.ends_with("ss") || w.ends_with("us");
}

std::vector<std::string_view> name_words(std::string_view name) {
    std::vector<std::string_view> words;
    for (std::size_t at = 0; at <= name.size();) {
        const std::size_t end = std::min(name.find('_', at), name.size());
        words.push_back(name.substr(at, end - at));
        at = end + 1;
    }
    return words;
}

// Whether "my NAME is VALUE" reads well without a label: a name that is one singular word
// ("age"), or, for an enum, words of at least three letters ending in a singular noun
// ("payload_class" -> "my payload class is medical"). Not "wait_ds", "passengers", nor an int's
// "minutes_late" (an int's words are as often a measure as a noun).
bool name_reads_as_noun(const model::Feature& f) {
    const std::vector<std::string_view> words = name_words(f.name);
    if (words.size() == 1) {
        return plain_word(words[0]) && singular(words[0]);
    }
    return f.kind == model::FeatureKind::Enum &&
           std::all_of(words.begin(), words.end(),
                       [](std::string_view w) { return plain_word(w) && w.size() >= 3; }) &&
           singular(words.back());
}

// A bool's natural phrase derived from its name, where the name's shape makes it certain:
// `can_swim` -> "I can swim" / "I cannot swim", `siren_on` -> "my siren is on" / "my siren is
// off". Empty otherwise (then the neutral "siren: yes").
std::string bool_phrase_from_name(const model::Feature& f, bool value) {
    const std::vector<std::string_view> words = name_words(f.name);
    if (words.size() < 2 || !std::all_of(words.begin(), words.end(), plain_word)) {
        return "";
    }
    auto join = [&](std::size_t from, std::size_t to) {
        std::string out;
        for (std::size_t i = from; i < to; ++i) {
            if (i > from) {
                out += ' ';
            }
            out.append(words[i]);
        }
        return out;
    };
    if (words[0] == "can") {
        return fmt::format("I {} {}", value ? "can" : "cannot", join(1, words.size()));
    }
    if (words.back() == "on" && singular(words[words.size() - 2])) {
        return fmt::format("my {} is {}", join(0, words.size() - 1), value ? "on" : "off");
    }
    return "";
}

} // namespace

std::string disclosure_phrase(const model::Culture& culture, model::FeatureId feature,
                              model::Value value) {
    const model::Feature& f = culture.features.at(feature);
    if (f.kind == model::FeatureKind::Bool) {
        // The author's phrase, else one the name makes certain, else the neutral form.
        if (!f.phrase_true.empty()) {
            return detail::inside_sentence(value != 0 ? f.phrase_true : f.phrase_false);
        }
        if (std::string derived = bool_phrase_from_name(f, value != 0); !derived.empty()) {
            return derived;
        }
        return fmt::format("{}: {}", feature_label(f), value_phrase(culture, feature, value));
    }
    // "my number of passengers is 31" reads well for a noun phrase the author chose and for a
    // name that reads as a noun; other names ("passengers", "wait_ds") get the neutral
    // "label: value".
    if (!f.label.empty() || name_reads_as_noun(f)) {
        return fmt::format("my {} is {}", feature_label(f), value_phrase(culture, feature, value));
    }
    return fmt::format("{}: {}", feature_label(f), value_phrase(culture, feature, value));
}

std::string count_phrase(std::size_t n, std::string_view singular, std::string_view plural) {
    return fmt::format("{} {}", n, n == 1 ? singular : plural);
}

} // namespace culture::explain
