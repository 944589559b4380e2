#pragma once
// Bounds the generated parser's recursion. ANTLR parses by recursive descent, so a deep enough
// input (`a implies a implies ...`, `x in x in ...`, `not a == not b == ...`) overflows the
// stack inside generated code, before any of our passes sees a tree. The parser recurses
// through the expression rule, and ANTLR keeps one precedence per active invocation of it: this
// listener reads that depth at every rule event and stops the parse beyond kMaxParseDepth.
//
// ANTLR 4.9 raises no event when a left-recursive rule is first entered, only at its operator
// loop iterations and at ordinary rules, so a pure prefix chain (`not not ...`, `- - ...`,
// brackets, `if`) raises none: check_tokens bounds those before parsing (kMaxNesting). Every
// other recursion passes an operator, where this guard sees it.
//
// 600 leaves room for the deepest input the token checks allow and keeps the stack small enough
// for sanitizer builds, whose frames in the generated code are several kilobytes.

#include "CultureParser.h"

#include <antlr4-runtime.h>
#include <cstdint>

namespace culture::syntax {

inline constexpr std::size_t kMaxParseDepth = 600;

// Thrown out of the parser when the limit is reached; `at` is the token being parsed.
struct TooDeep {
    antlr4::Token* at;
};

// The generated parser, with the depth of its expression recursion readable.
class GuardedParser : public culture_grammar::CultureParser {
  public:
    using CultureParser::CultureParser;
    std::size_t expression_depth() const { return _precedenceStack.size(); }
};

class DepthGuardListener : public antlr4::tree::ParseTreeListener {
  public:
    explicit DepthGuardListener(GuardedParser& parser) : parser_(parser) {}

    void enterEveryRule(antlr4::ParserRuleContext* /*ctx*/) override {
        if (parser_.expression_depth() > kMaxParseDepth) {
            throw TooDeep{parser_.getCurrentToken()};
        }
    }
    void exitEveryRule(antlr4::ParserRuleContext* /*ctx*/) override {}
    void visitTerminal(antlr4::tree::TerminalNode* /*node*/) override {}
    void visitErrorNode(antlr4::tree::ErrorNode* /*node*/) override {}

  private:
    GuardedParser& parser_;
};

} // namespace culture::syntax
