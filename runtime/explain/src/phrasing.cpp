// Names and values in the words of an explanation: labels, units, display names, plurals.
// Hypotheses are in hypothesis.cpp.

#include "culture/explain/explain.h"
#include "culture/explain/values.h"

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

std::string disclosure_phrase(const model::Culture& culture, model::FeatureId feature,
                              model::Value value) {
    const model::Feature& f = culture.features.at(feature);
    // "my number of passengers is 31" reads well for a noun phrase the author chose, and for a
    // name that is one singular word ("age"); other names ("passengers", "wait_ds") and yes/no
    // values get the neutral "label: value".
    const bool one_singular_word = f.name.find('_') == std::string::npos && !f.name.empty() &&
                                   f.name.back() != 's' && argument_phrase(f.name) == f.name;
    if (f.kind != model::FeatureKind::Bool && (!f.label.empty() || one_singular_word)) {
        return fmt::format("my {} is {}", feature_label(f), value_phrase(culture, feature, value));
    }
    return fmt::format("{}: {}", feature_label(f), value_phrase(culture, feature, value));
}

std::string count_phrase(std::size_t n, std::string_view singular, std::string_view plural) {
    return fmt::format("{} {}", n, n == 1 ? singular : plural);
}

} // namespace culture::explain
