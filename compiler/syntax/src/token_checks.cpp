#include "token_checks.h"

#include "CultureLexer.h"
#include "CultureParser.h"
#include "culture/base/text.h"
#include "culture/syntax/parse.h"

#include <fmt/format.h>

namespace culture::syntax {

namespace {

using L = culture_grammar::CultureLexer;
using diagnostics::Code;

enum class Shape : std::uint8_t { Open, Close, Operand, Other };

struct TokenShapes {
    std::vector<Shape> shape;
    std::vector<bool> minus;
};

TokenShapes classify(const antlr4::dfa::Vocabulary& vocabulary,
                     const antlr4::misc::IntervalSet& names) {
    TokenShapes t;
    const std::size_t n = vocabulary.getMaxTokenType() + 1;
    t.shape.assign(n, Shape::Other);
    t.minus.assign(n, false);
    for (std::size_t type = 0; type < n; ++type) {
        const std::string literal = vocabulary.getLiteralName(type);
        if (literal == "'('" || literal == "'{'") {
            t.shape[type] = Shape::Open;
        } else if (literal == "')'" || literal == "'}'") {
            t.shape[type] = Shape::Close;
        } else if (literal == "'-'") {
            t.minus[type] = true;
        }
    }
    for (std::size_t type :
         {L::INT, L::IDENT, L::TRUE, L::FALSE, L::FLOAT, L::STRING, L::SELF, L::OTHER}) {
        t.shape[type] = Shape::Operand;
    }
    for (const ssize_t type : names.toList()) {
        if (type >= 0 && static_cast<std::size_t>(type) < n) {
            t.shape[static_cast<std::size_t>(type)] = Shape::Operand;
        }
    }
    return t;
}

// Declarations and verifier items start fresh expressions. These words are contextual keywords
// (also names, in expressions too), so check_tokens takes one for an item's start only where a
// name cannot be: after a complete operand (or `bool`), or (`hypothesis:`, `fact:`) before `:`.
bool starts_item(std::size_t type) {
    switch (type) {
    case L::HYPOTHESIS:
    case L::FACT:
    case L::DEF:
    case L::REQUIRE:
    case L::ARGUMENT:
    case L::MOTION:
    case L::TEMPLATE:
    case L::ATTACKS:
        return true;
    default:
        return false;
    }
}

std::string describe_byte(unsigned char c, bool hint) {
    // Operators of other languages, with the word this one uses.
    switch (hint ? c : 0) {
    case '&':
        return "unexpected character `&`: write `and` (as in `a and b`)";
    case '|':
        return "unexpected character `|`: write `or` (as in `a or b`)";
    case '!':
        return "unexpected character `!`: write `not` (as in `not a`); `!=` means not equal";
    default:
        break;
    }
    if (c >= 0x21 && c < 0x7f) {
        return fmt::format("unexpected character `{}`", static_cast<char>(c));
    }
    if (c >= 0x80) {
        return fmt::format("non-ASCII byte 0x{:02X} outside a string or comment", c);
    }
    return fmt::format("control character 0x{:02X}", c);
}

// Marks every byte that is not part of well-formed UTF-8 and reports the first of each line
// (E008, with a count of the others, so binary garbage gives one error a line, not a flood):
// source files are UTF-8 everywhere, comments and strings included, so that every later
// consumer (JSON export, the terminal, the editor) can take the text as it is.
std::vector<bool> report_invalid_utf8(const std::string& text, diagnostics::FileId id,
                                      diagnostics::Diagnostics& diags) {
    std::vector<bool> invalid;
    std::size_t first = 0;     // first bad byte of the current line
    std::size_t bad_bytes = 0; // bad bytes seen on the current line
    auto report = [&] {
        if (bad_bytes > 0) {
            const auto at = static_cast<std::uint32_t>(first);
            std::string message = fmt::format("invalid UTF-8: byte 0x{:02X}",
                                              static_cast<unsigned char>(text[first]));
            if (bad_bytes > 1) {
                message += fmt::format(" (and {} more bad bytes on this line)", bad_bytes - 1);
            }
            diags.report(Code::E008, {id, at, at + 1},
                         message + "; source files must be UTF-8 throughout");
            bad_bytes = 0;
        }
    };
    for (std::size_t i = 0; i < text.size() && !diags.saturated();) {
        const auto u = static_cast<unsigned char>(text[i]);
        if (u < 0x80) {
            if (u == '\n') {
                report();
            }
            ++i;
            continue;
        }
        const std::size_t length = base::utf8_sequence_length(text, i);
        if (length != 0) {
            i += length;
            continue;
        }
        if (invalid.empty()) {
            invalid.assign(text.size(), false);
        }
        if (bad_bytes++ == 0) {
            first = i;
        }
        invalid[i++] = true;
    }
    report();
    return invalid;
}

// A string literal must hold displayable text: a raw NUL, ESC or other control character in a
// sentence would reach the terminal of everyone who plays the culture (E009, once per literal).
// Tabs are allowed; a newline is written `\n`. Invalid UTF-8 is E008's, reported already.
void check_string_text(const std::string& text, std::uint32_t begin, std::uint32_t end,
                       diagnostics::FileId id, diagnostics::Diagnostics& diags) {
    const std::string_view body(text.data() + begin, end - begin);
    for (std::size_t i = 0; i < body.size();) {
        const std::size_t length = base::utf8_sequence_length(body, i);
        if (length == 0) {
            ++i;
            continue;
        }
        const std::uint32_t cp = base::utf8_code_point(body, i, length);
        if (base::is_control(cp)) {
            const auto at = static_cast<std::uint32_t>(begin + i);
            diags.report(Code::E009, {id, at, at + 1},
                         fmt::format("{} inside a string; strings hold displayable text "
                                     "(write a newline as \\n, a tab as \\t)",
                                     base::describe({i, false, cp})));
            return;
        }
        i += length;
    }
}

} // namespace

antlr4::misc::IntervalSet name_tokens(const antlr4::Parser& parser) {
    const antlr4::atn::ATN& atn = parser.getATN();
    return atn.nextTokens(atn.ruleToStartState[culture_grammar::CultureParser::RuleName]);
}

bool check_tokens(antlr4::CommonTokenStream& tokens, const antlr4::dfa::Vocabulary& vocabulary,
                  const antlr4::misc::IntervalSet& names, const diagnostics::SourceFile& file,
                  diagnostics::FileId id, diagnostics::Diagnostics& diags) {
    const TokenShapes shapes = classify(vocabulary, names);
    const std::vector<antlr4::Token*>& all = tokens.getTokens();
    const std::string& text = file.text();
    const std::vector<bool> invalid_utf8 = report_invalid_utf8(text, id, diags);
    int depth = 0;
    int prefix_run = 0;
    int open_ifs = 0;
    std::vector<int> ifs_at_level{0};
    bool previous_operand = false;
    std::size_t previous_type = antlr4::Token::EOF;
    antlr4::Token* bad_run = nullptr; // first token of a run of bad characters
    std::uint32_t bad_end = 0;
    auto flush_bad = [&] {
        if (bad_run != nullptr) {
            const auto begin = static_cast<std::uint32_t>(bad_run->getStartIndex());
            const auto c = static_cast<unsigned char>(text[begin]);
            // The operator hints fit a lone `&`, `|` or `!`, not a run of garbage.
            std::string message = describe_byte(c, bad_end - begin <= 2);
            const bool doubled = bad_end - begin == 2 && text[begin + 1] == text[begin];
            if (doubled && (c == '&' || c == '|')) {
                message = c == '&' ? "unexpected `&&`: write `and` (as in `a and b`)"
                                   : "unexpected `||`: write `or` (as in `a or b`)";
            } else if (bad_end - begin > 1) {
                message += fmt::format(" (and {} more bad bytes)", bad_end - begin - 1);
            }
            diags.report(Code::E002, {id, begin, begin + 1}, std::move(message));
            bad_run = nullptr;
        }
    };
    // The type of the next token the parser sees (comments are skipped by the lexer already).
    auto next_type = [&](std::size_t i) -> std::size_t {
        for (++i; i < all.size(); ++i) {
            const std::size_t t = all[i]->getType();
            if (t != L::BAD_CHAR && t != L::UNTERMINATED_COMMENT) {
                return t;
            }
        }
        return antlr4::Token::EOF;
    };
    for (std::size_t index = 0; index < all.size(); ++index) {
        antlr4::Token* token = all[index];
        const std::size_t type = token->getType();
        if (type == antlr4::Token::EOF) {
            break;
        }
        auto* writable = dynamic_cast<antlr4::WritableToken*>(token);
        const auto begin = static_cast<std::uint32_t>(token->getStartIndex());
        const auto end = static_cast<std::uint32_t>(token->getStopIndex() + 1);
        if (type == L::BAD_CHAR) {
            if (!invalid_utf8.empty() && invalid_utf8[begin]) {
                // Reported as E008 already; hidden, and it ends a run of other bad bytes.
                flush_bad();
                if (writable != nullptr) {
                    writable->setChannel(antlr4::Token::HIDDEN_CHANNEL);
                }
                continue;
            }
            if (bad_run == nullptr || begin != bad_end) {
                flush_bad();
                bad_run = token;
            }
            bad_end = end;
            if (writable != nullptr) {
                writable->setChannel(antlr4::Token::HIDDEN_CHANNEL);
            }
            continue;
        }
        flush_bad();
        if (type == L::STRING || type == L::UNTERMINATED_STRING) {
            check_string_text(text, begin, end, id, diags);
        }
        if (type == L::UNTERMINATED_STRING) {
            diags.report(Code::E003, {id, begin, begin + 1},
                         "unterminated string: add the closing `\"` on the same line");
            if (writable != nullptr) {
                writable->setType(L::STRING);
            }
        } else if (type == L::UNTERMINATED_COMMENT) {
            diags.report(Code::E001, {id, begin, begin + 2},
                         "unterminated block comment: `/*` has no matching `*/`");
            if (writable != nullptr) {
                writable->setChannel(antlr4::Token::HIDDEN_CHANNEL);
            }
            continue;
        }
        const Shape shape = type < shapes.shape.size() ? shapes.shape[type] : Shape::Other;
        const bool before_colon = (type == L::HYPOTHESIS || type == L::FACT) &&
                                  vocabulary.getLiteralName(next_type(index)) == "':'";
        // `feature f: bool` is the one declaration that ends in a keyword.
        if (starts_item(type) && (previous_operand || previous_type == L::BOOL || before_colon)) {
            open_ifs -= ifs_at_level.back();
            ifs_at_level.back() = 0;
            prefix_run = 0;
        }
        if (shape == Shape::Open) {
            ++depth;
            ifs_at_level.push_back(0);
        } else if (shape == Shape::Close) {
            if (depth > 0) {
                --depth;
                open_ifs -= ifs_at_level.back();
                ifs_at_level.pop_back();
            }
        } else if (type == L::NOT || (shapes.minus[type] && !previous_operand)) {
            ++prefix_run;
        } else if (type == L::IF) {
            ++open_ifs;
            ++ifs_at_level.back();
        } else if (shape == Shape::Operand) {
            prefix_run = 0;
        }
        previous_operand = shape == Shape::Operand || shape == Shape::Close;
        previous_type = type;
        if (depth + prefix_run + open_ifs > kMaxNesting) {
            diags.report(Code::E004, {id, begin, end},
                         fmt::format("nesting deeper than {} levels (brackets, `not`, `-`, "
                                     "`if`); simplify the expression or split it with `def`",
                                     kMaxNesting));
            return false;
        }
    }
    flush_bad();
    return true;
}

} // namespace culture::syntax
