#include "error_listener.h"

#include "CultureParser.h"
#include "token_checks.h"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <set>

namespace culture::syntax {

namespace {

using culture_grammar::CultureParser;

std::string describe_token(antlr4::Token* token) {
    if (token == nullptr || token->getType() == antlr4::Token::EOF) {
        return "end of file";
    }
    std::string text = token->getText();
    if (text.size() > 40) {
        text = text.substr(0, 37) + "...";
    }
    for (char& c : text) {
        if (static_cast<unsigned char>(c) < 0x20) {
            c = ' ';
        }
    }
    return fmt::format("`{}`", text);
}

std::string describe_expected(size_t type, const antlr4::dfa::Vocabulary& vocabulary) {
    switch (type) {
    case antlr4::Token::EOF:
        return "end of file";
    case CultureParser::IDENT:
        return "a name";
    case CultureParser::INT:
        return "an integer";
    case CultureParser::FLOAT:
        return "a number";
    case CultureParser::STRING:
        return "a string";
    default:
        break;
    }
    std::string name = vocabulary.getLiteralName(type);
    if (name.size() >= 2 && name.front() == '\'') {
        return fmt::format("`{}`", name.substr(1, name.size() - 2));
    }
    return vocabulary.getDisplayName(type);
}

// "a name, `(` or an integer" from an expected-token set; expression starts are one item.
std::string expected_list(antlr4::Parser& parser) {
    antlr4::misc::IntervalSet expected;
    try {
        expected = parser.getExpectedTokens();
    } catch (...) {
        return {};
    }
    const std::vector<ssize_t> types = expected.toList();
    // Where a name goes, the contextual keywords (Culture.g4's `name` rule) are names too: one
    // item, "a name". `feature` is one of them except where a type is named (`p: feature`).
    const antlr4::misc::IntervalSet names = name_tokens(parser);
    const auto feature = static_cast<size_t>(CultureParser::FEATURE);
    bool name_expected = true;
    for (ssize_t t : names.toList()) {
        if (static_cast<size_t>(t) != feature && !expected.contains(static_cast<size_t>(t))) {
            name_expected = false;
        }
    }
    const bool feature_is_name =
        name_expected && !expected.contains(static_cast<size_t>(CultureParser::INT_KW));
    const bool expression = expected.contains(static_cast<size_t>(CultureParser::INT)) &&
                            expected.contains(static_cast<size_t>(CultureParser::SELF)) &&
                            expected.contains(static_cast<size_t>(CultureParser::IDENT));
    std::vector<std::string> items;
    if (expression) {
        items.push_back("an expression");
    }
    static const std::set<size_t> kExpressionStarts = {
        CultureParser::INT,   CultureParser::TRUE,  CultureParser::FALSE, CultureParser::SELF,
        CultureParser::OTHER, CultureParser::IDENT, CultureParser::NOT,   CultureParser::IF,
    }; // and the anonymous '(' and '-' tokens, recognised by their literal names below
    for (ssize_t t : types) {
        const auto type = static_cast<size_t>(t);
        const std::string literal = parser.getVocabulary().getLiteralName(type);
        const bool starts_expression =
            kExpressionStarts.count(type) || literal == "'('" || literal == "'-'";
        if (expression && starts_expression) {
            continue;
        }
        if (name_expected && type != CultureParser::IDENT && names.contains(type) &&
            (type != feature || feature_is_name)) {
            continue;
        }
        items.push_back(describe_expected(type, parser.getVocabulary()));
    }
    if (items.empty()) {
        return {};
    }
    if (items.size() > 8) {
        items.resize(8);
        items.push_back("...");
    }
    std::string out = items[0];
    for (std::size_t i = 1; i < items.size(); ++i) {
        out += (i + 1 == items.size() ? " or " : ", ") + items[i];
    }
    return out;
}

// A hint for the mistakes authors make most: a keyword where a name goes, `=` for `==`.
std::string hint(antlr4::Parser& parser, antlr4::Token* offending, bool failed_predicate) {
    if (offending == nullptr || offending->getType() == antlr4::Token::EOF) {
        return {};
    }
    antlr4::misc::IntervalSet expected;
    try {
        expected = parser.getExpectedTokens();
    } catch (...) {
        return {};
    }
    const std::string text = offending->getText();
    const auto type = offending->getType();
    const bool word = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
        return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
    });
    const bool name_expected = expected.contains(static_cast<size_t>(CultureParser::IDENT));
    if (word && name_expected && !name_tokens(parser).contains(type)) {
        return fmt::format(" (`{}` is a reserved word of the language and cannot be a name; "
                           "rename it, for example `{}_`)",
                           text, text);
    }
    if (word && type != CultureParser::IDENT && name_tokens(parser).contains(type) &&
        (failed_predicate || (name_expected && expected.contains(static_cast<size_t>(type))))) {
        // A contextual keyword where an operand goes, followed by what no operand is: the
        // grammar's keywordIsOperand() took it for the start of the next declaration or item.
        return fmt::format(" (`{}` begins the next declaration or item here, so what is "
                           "before it is unfinished)",
                           text);
    }
    if (type == CultureParser::FEATURE && name_expected &&
        !expected.contains(static_cast<size_t>(CultureParser::FEATURE))) {
        // The one contextual keyword that is not a type name: `p: feature` is a parameter kind.
        return " (`feature` cannot name a type: a parameter `p: feature` takes a feature; rename "
               "it, for example `feature_`)";
    }
    if (text == "when") {
        // `attacks B when ...`: authors reach for conditional attacks (issue 18).
        return " (an attack holds between every pair: to make a rule apply only when the speaker "
               "meets a condition, put the condition in the attacker's `hypothesis:` and `fact:`, "
               "or split it into two arguments; grammar/README.md, \"Conditional rules\")";
    }
    if (text == "=") {
        // Where `=` itself is not expected, it is a comparison written as in mathematics.
        for (ssize_t t : expected.toList()) {
            if (parser.getVocabulary().getLiteralName(static_cast<size_t>(t)) == "'='") {
                return {};
            }
        }
        return " (to compare, write `==`)";
    }
    return {};
}

} // namespace

void ErrorListener::syntaxError(antlr4::Recognizer* recognizer, antlr4::Token* offending,
                                size_t /*line*/, size_t /*column*/, const std::string& message,
                                std::exception_ptr error) {
    bool failed_predicate = false;
    if (error) {
        try {
            std::rethrow_exception(error);
        } catch (const antlr4::FailedPredicateException&) {
            failed_predicate = true;
        } catch (...) {
        }
    }
    diagnostics::SourceRange range{file_, 0, 0};
    if (offending != nullptr && offending->getType() != antlr4::Token::EOF) {
        range.begin = static_cast<std::uint32_t>(offending->getStartIndex());
        range.end = static_cast<std::uint32_t>(offending->getStopIndex() + 1);
    } else if (offending != nullptr) {
        range.begin = range.end = static_cast<std::uint32_t>(offending->getStartIndex());
    }
    std::string text;
    if (auto* parser = dynamic_cast<antlr4::Parser*>(recognizer)) {
        const std::string expected = expected_list(*parser);
        const bool missing = message.rfind("missing ", 0) == 0;
        text = missing
                   ? fmt::format("missing {} before {}", expected.empty() ? "a token" : expected,
                                 describe_token(offending))
                   : fmt::format("unexpected {}", describe_token(offending));
        if (!missing && !expected.empty()) {
            text += fmt::format("; expected {}", expected);
        }
        text += hint(*parser, offending, failed_predicate);
    } else {
        text = message; // lexer: cannot happen (BAD_CHAR catches everything), kept for safety
    }
    diags_.report(diagnostics::Code::E001, range, std::move(text));
    if (diags_.saturated()) {
        throw TooManyErrors{};
    }
}

} // namespace culture::syntax
