#pragma once
// Rewrites ANTLR's syntax errors ("mismatched input 'x' expecting {...}") into our diagnostics:
// E001 with the offending token underlined and the expected tokens spelled as the user writes
// them.

#include "culture/diagnostics/diagnostic.h"

#include <antlr4-runtime.h>

namespace culture::syntax {

class ErrorListener : public antlr4::BaseErrorListener {
  public:
    ErrorListener(diagnostics::FileId file, diagnostics::Diagnostics& diags)
        : file_(file), diags_(diags) {}

    void syntaxError(antlr4::Recognizer* recognizer, antlr4::Token* offending, size_t line,
                     size_t column, const std::string& message, std::exception_ptr error) override;

  private:
    diagnostics::FileId file_;
    diagnostics::Diagnostics& diags_;
};

// Thrown out of the parser once too many errors were reported, so garbage input ends quickly.
struct TooManyErrors {};

} // namespace culture::syntax
