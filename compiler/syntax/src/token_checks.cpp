#include "token_checks.h"

#include "CultureLexer.h"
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

TokenShapes classify(const antlr4::dfa::Vocabulary& vocabulary) {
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
    return t;
}

// Declarations and verifier items start fresh expressions.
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

} // namespace

bool check_tokens(antlr4::CommonTokenStream& tokens, const antlr4::dfa::Vocabulary& vocabulary,
                  const diagnostics::SourceFile& file, diagnostics::FileId id,
                  diagnostics::Diagnostics& diags) {
    const TokenShapes shapes = classify(vocabulary);
    const std::string& text = file.text();
    int depth = 0;
    int prefix_run = 0;
    int open_ifs = 0;
    std::vector<int> ifs_at_level{0};
    bool previous_operand = false;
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
    for (antlr4::Token* token : tokens.getTokens()) {
        const std::size_t type = token->getType();
        if (type == antlr4::Token::EOF) {
            break;
        }
        auto* writable = dynamic_cast<antlr4::WritableToken*>(token);
        const auto begin = static_cast<std::uint32_t>(token->getStartIndex());
        const auto end = static_cast<std::uint32_t>(token->getStopIndex() + 1);
        if (type == L::BAD_CHAR) {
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
        if (starts_item(type)) {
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
