// A reason's sentence as the hypothesis a speaker raises: "I am older than you." becomes "I may
// be older than you". English cannot be parsed by a table of words, so the rewrite is done only
// where its result is certain to be grammatical:
//
//   - "I" + auxiliary ("I am", "I have", "I was", "I can", "I am not", ...);
//   - "I" + a verb we can tell the tense of: a known irregular past or a regular "-ed" past
//     ("I booked" -> "I may have booked"), otherwise a present verb ("I need" -> "I may need");
//   - a short subject ("My vessel", "My cohort's results", "There") + auxiliary, where the
//     subject contains no clause (no conjunction, relative pronoun, comma or second pronoun);
//   - determiner + singular noun + a verb in the third person ("My officer outranks yours").
//
// and only in a sentence of one clause: "may" hedges the clause it is put in, so in "I carry
// medical supplies and you do not" it would hedge the speaker's part and leave "you do not" a
// claim about the adversary, which is not what a hypothesis says (the meaning would change).
// A sentence with a comma, semicolon or colon or a conjunction that may start a clause ("and",
// "but", "so", "because", ...) is never rewritten.
//
// Anything else gets the neutral form "Perhaps <sentence>", which is always grammatical and
// hedges the whole sentence: clauses joined by a semicolon are joined by "and" under it
// ("Perhaps my exam counts and yours is a mock"), so that none reads as asserted. An author who
// wants other words writes `hypothesis "..."` after the argument's sentence.

#include "culture/explain/explain.h"
#include "sentence.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <fmt/format.h>
#include <optional>
#include <vector>

namespace culture::explain {

using detail::strip_full_stop;

namespace {

std::vector<std::string_view> split_words(std::string_view s) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && s[i] == ' ') {
            ++i;
        }
        const std::size_t begin = i;
        while (i < s.size() && s[i] != ' ') {
            ++i;
        }
        if (i > begin) {
            words.push_back(s.substr(begin, i - begin));
        }
    }
    return words;
}

// words[from, to) joined by spaces.
std::string join_words(const std::vector<std::string_view>& words, std::size_t from,
                       std::size_t to = std::string_view::npos) {
    std::string out;
    for (std::size_t i = from; i < words.size() && i < to; ++i) {
        out += i == from ? "" : " ";
        out += words[i];
    }
    return out;
}

std::string lower(std::string_view w) {
    std::string out(w);
    for (char& c : out) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return out;
}

bool ends_with(std::string_view s, std::string_view tail) {
    return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

bool is_plain_word(std::string_view w) {
    return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) {
        return std::islower(static_cast<unsigned char>(c)) != 0;
    });
}

template <std::size_t N>
bool one_of(std::string_view w, const std::array<std::string_view, N>& set) {
    return std::find(set.begin(), set.end(), w) != set.end();
}

// Auxiliaries (with their negations) and what they become after "may".
struct Auxiliary {
    std::string_view word;
    std::string_view hedged;
};
constexpr std::array<Auxiliary, 26> kAuxiliaries{{
    {"am not", "may not be"},
    {"is not", "may not be"},
    {"are not", "may not be"},
    {"isn't", "may not be"},
    {"aren't", "may not be"},
    {"was not", "may not have been"},
    {"were not", "may not have been"},
    {"wasn't", "may not have been"},
    {"weren't", "may not have been"},
    {"has not", "may not have"},
    {"have not", "may not have"},
    {"hasn't", "may not have"},
    {"haven't", "may not have"},
    {"will not", "may not"},
    {"won't", "may not"},
    {"cannot", "may not be able to"},
    {"can't", "may not be able to"},
    {"am", "may be"},
    {"is", "may be"},
    {"are", "may be"},
    {"was", "may have been"},
    {"were", "may have been"},
    {"has", "may have"},
    {"have", "may have"},
    {"will", "may"},
    {"can", "may be able to"},
}};

// The auxiliary starting at words[i] (two-word negations first): its length in words.
std::optional<std::pair<std::size_t, std::string_view>>
auxiliary_at(const std::vector<std::string_view>& words, std::size_t i) {
    for (const Auxiliary& aux : kAuxiliaries) {
        const std::size_t space = aux.word.find(' ');
        if (space == std::string_view::npos) {
            if (lower(words[i]) == aux.word) {
                return std::pair{std::size_t{1}, aux.hedged};
            }
        } else if (i + 1 < words.size() && lower(words[i]) == aux.word.substr(0, space) &&
                   lower(words[i + 1]) == aux.word.substr(space + 1)) {
            return std::pair{std::size_t{2}, aux.hedged};
        }
    }
    if (lower(words[i]) == "must") {
        return std::pair{std::size_t{1}, std::string_view("may have to")};
    }
    if (lower(words[i]) == "had") {
        return std::pair{std::size_t{1}, std::string_view("may have had")};
    }
    return std::nullopt;
}

// Irregular simple pasts and their past participles.
struct Irregular {
    std::string_view past;
    std::string_view participle;
};
constexpr std::array<Irregular, 64> kIrregular{{
    {"arose", "arisen"}, {"ate", "eaten"},        {"became", "become"},
    {"began", "begun"},  {"bought", "bought"},    {"brought", "brought"},
    {"built", "built"},  {"came", "come"},        {"caught", "caught"},
    {"chose", "chosen"}, {"did", "done"},         {"drew", "drawn"},
    {"drove", "driven"}, {"fell", "fallen"},      {"felt", "felt"},
    {"flew", "flown"},   {"forgot", "forgotten"}, {"fought", "fought"},
    {"found", "found"},  {"gave", "given"},       {"got", "got"},
    {"grew", "grown"},   {"heard", "heard"},      {"held", "held"},
    {"hid", "hidden"},   {"kept", "kept"},        {"knew", "known"},
    {"laid", "laid"},    {"led", "led"},          {"left", "left"},
    {"lent", "lent"},    {"lost", "lost"},        {"made", "made"},
    {"meant", "meant"},  {"met", "met"},          {"paid", "paid"},
    {"ran", "run"},      {"rang", "rung"},        {"rode", "ridden"},
    {"rose", "risen"},   {"sat", "sat"},          {"said", "said"},
    {"saw", "seen"},     {"sent", "sent"},        {"slept", "slept"},
    {"sold", "sold"},    {"spent", "spent"},      {"spoke", "spoken"},
    {"stood", "stood"},  {"stole", "stolen"},     {"swam", "swum"},
    {"took", "taken"},   {"taught", "taught"},    {"thought", "thought"},
    {"threw", "thrown"}, {"told", "told"},        {"understood", "understood"},
    {"went", "gone"},    {"woke", "woken"},       {"won", "won"},
    {"wore", "worn"},    {"wrote", "written"},    {"sang", "sung"},
    {"shook", "shaken"},
}};

// Words that may stand between "I" and the verb: "I always arrive" -> "I may always arrive".
constexpr std::array<std::string_view, 10> kAdverbs{"always", "never", "often", "already", "also",
                                                    "still",  "just",  "only",  "usually", "first"};

// "I" + verb: the hedged sentence, or nullopt when the word after "I" is not clearly a verb.
std::optional<std::string> hedge_after_i(const std::vector<std::string_view>& words) {
    std::size_t i = 1;
    while (i < words.size() &&
           (one_of(words[i], kAdverbs) || (is_plain_word(words[i]) && ends_with(words[i], "ly")))) {
        ++i;
    }
    if (i >= words.size() || !is_plain_word(words[i])) {
        return std::nullopt;
    }
    const std::string_view verb = words[i];
    const std::string adverbs = join_words(words, 1, i);
    const std::string rest = join_words(words, i + 1);
    auto sentence = [&](std::string_view verb_phrase) {
        return fmt::format("I may{}{} {}{}{}", adverbs.empty() ? "" : " ", adverbs, verb_phrase,
                           rest.empty() ? "" : " ", rest);
    };
    for (const Irregular& irregular : kIrregular) {
        if (verb == irregular.past) {
            return sentence(fmt::format("have {}", irregular.participle));
        }
    }
    if (ends_with(verb, "ed") && !ends_with(verb, "eed") && verb.size() > 3) {
        return sentence(fmt::format("have {}", verb));
    }
    // A present verb after "I" is its base form, unless the word is not a verb at all ("I
    // alone ...", "I myself ..."); a third-person "-s" means it is not.
    constexpr std::array<std::string_view, 6> not_verbs{"alone",      "myself", "too",
                                                        "personally", "and",    "or"};
    if (one_of(verb, not_verbs) || (ends_with(verb, "s") && !ends_with(verb, "ss"))) {
        return std::nullopt;
    }
    return sentence(verb);
}

// The sentence with words[at, at + count) replaced by `replacement`.
std::string sentence_with(const std::vector<std::string_view>& words, std::size_t at,
                          std::size_t count, std::string_view replacement) {
    std::string out = join_words(words, 0, at);
    out += ' ';
    out += replacement;
    const std::string rest = join_words(words, at + count);
    if (!rest.empty()) {
        out += ' ';
        out += rest;
    }
    return out;
}

// Words a subject noun phrase may start with.
constexpr std::array<std::string_view, 16> kDeterminers{
    "my",  "our", "the",   "this",  "that", "these", "those", "its",
    "his", "her", "their", "every", "each", "there", "it",    "your"};
// Words that start a clause or a list inside what would be the subject: the auxiliary after
// them may belong to another clause, so no rewrite.
constexpr std::array<std::string_view, 20> kClauseWords{
    "that", "which", "who", "whom",  "whose", "where", "when",  "while", "because", "and",
    "but",  "or",    "if",  "since", "as",    "than",  "until", "i",     "you",     "we"};

// "My officer outranks yours" -> "outrank": a verb in the third person singular.
std::optional<std::string> third_person_base(std::string_view word) {
    if (!is_plain_word(word) || word.size() < 4 || !ends_with(word, "s") || ends_with(word, "ss") ||
        ends_with(word, "us") || ends_with(word, "is")) {
        return std::nullopt;
    }
    if (ends_with(word, "ies")) {
        return std::string(word.substr(0, word.size() - 3)) + "y";
    }
    for (std::string_view tail : {"ches", "shes", "sses", "xes", "zes", "oes"}) {
        if (ends_with(word, tail)) {
            return std::string(word.substr(0, word.size() - 2));
        }
    }
    return std::string(word.substr(0, word.size() - 1));
}

std::optional<std::string> hedge_subject(const std::vector<std::string_view>& words) {
    if (!one_of(std::string_view(lower(words[0])), kDeterminers)) {
        return std::nullopt;
    }
    constexpr std::size_t kMaxSubjectWords = 6;
    bool simple = true; // every word so far could be a modifier or a singular noun
    for (std::size_t i = 1; i < words.size() && i <= kMaxSubjectWords; ++i) {
        if (auto aux = auxiliary_at(words, i)) {
            return sentence_with(words, i, aux->first, aux->second);
        }
        const std::string w = lower(words[i]);
        if (one_of(std::string_view(w), kClauseWords) ||
            w.find_first_of(",;:") != std::string::npos || ends_with(w, "ed") ||
            !std::all_of(w.begin(), w.end(), [](char c) {
                return std::islower(static_cast<unsigned char>(c)) != 0 || c == '\'' || c == '-';
            })) {
            return std::nullopt;
        }
        // Determiner + modifiers + a singular noun + a third-person verb ("My commanding officer
        // outranks yours"); not when the next word is an auxiliary ("My car parts are").
        const bool plural = ends_with(w, "s") && !ends_with(w, "ss") && !ends_with(w, "us");
        simple =
            simple && !plural && w.find('\'') == std::string::npos && w != "there" && w != "it";
        if (simple && i <= 3 && i + 1 < words.size() && !auxiliary_at(words, i + 1) &&
            (i + 2 >= words.size() || !auxiliary_at(words, i + 2))) {
            if (std::optional<std::string> base = third_person_base(words[i + 1])) {
                return sentence_with(words, i + 1, 1, "may " + *base);
            }
        }
    }
    return std::nullopt;
}

// Words that may join two clauses: a sentence holding one is not rewritten (see the top).
constexpr std::array<std::string_view, 14> kClauseJoins{
    "and",    "but",     "or",       "nor",    "so",      "yet",    "while",
    "whilst", "whereas", "although", "though", "because", "unless", "whereby"};

bool one_clause(const std::vector<std::string_view>& words) {
    return std::none_of(words.begin(), words.end(), [](std::string_view w) {
        return w.find_first_of(",;:") != std::string_view::npos ||
               one_of(std::string_view(lower(w)), kClauseJoins);
    });
}

// "A; B" -> "A and B", "A; but B" -> "A but B": one sentence for "Perhaps" to hedge whole.
std::string join_semicolons(std::string_view s) {
    std::string out;
    std::size_t i = 0;
    while (i < s.size()) {
        const std::size_t semi = s.find(';', i);
        out += s.substr(i, semi == std::string_view::npos ? std::string_view::npos : semi - i);
        if (semi == std::string_view::npos) {
            break;
        }
        i = semi + 1;
        while (i < s.size() && s[i] == ' ') {
            ++i;
        }
        const std::vector<std::string_view> next = split_words(s.substr(i));
        const bool joined = !next.empty() && one_of(std::string_view(lower(next[0])), kClauseJoins);
        out += joined ? " " : " and ";
    }
    return out;
}

// The neutral form of the whole sentence.
std::string perhaps(std::string_view s, const std::vector<std::string_view>& words) {
    std::string out = fmt::format("Perhaps {}", join_semicolons(s));
    if (detail::lower_inside_sentence(words[0])) {
        out[8] = static_cast<char>(std::tolower(static_cast<unsigned char>(out[8])));
    }
    return out;
}

} // namespace

std::string as_hypothesis(std::string_view sentence) {
    const std::string_view s = strip_full_stop(sentence);
    const std::vector<std::string_view> words = split_words(s);
    if (words.empty()) {
        return "Perhaps so";
    }
    if (!one_clause(words)) {
        return perhaps(s, words);
    }
    // Already hedged, in its only clause ("My battery is low: a detour could strand me" is two,
    // and only the second is hedged).
    constexpr std::array<std::string_view, 4> already_hedged{"may", "might", "could", "perhaps"};
    if (std::any_of(words.begin(), words.end(), [&](std::string_view w) {
            return one_of(std::string_view(lower(w)), already_hedged);
        })) {
        return std::string(s);
    }
    if (lower(words[0]) == "i" && words.size() > 1) {
        if (auto aux = auxiliary_at(words, 1)) {
            return sentence_with(words, 1, aux->first, aux->second);
        }
        if (std::optional<std::string> hedged = hedge_after_i(words)) {
            return *hedged;
        }
    }
    // "I'm" / "I've" (and "I'm not" / "I've not").
    struct Contraction {
        std::string_view word, hedged, negated;
    };
    for (const Contraction& c : {Contraction{"I'm", "I may be", "I may not be"},
                                 Contraction{"I've", "I may have", "I may not have"}}) {
        if (words[0] == c.word && words.size() > 1) {
            const bool negated = words[1] == "not";
            const std::string rest = join_words(words, negated ? 2 : 1);
            return fmt::format("{}{}{}", negated ? c.negated : c.hedged, rest.empty() ? "" : " ",
                               rest);
        }
    }
    if (std::optional<std::string> hedged = hedge_subject(words)) {
        return *hedged;
    }
    return perhaps(s, words);
}

} // namespace culture::explain
