#pragma once
// Checks on the token stream before parsing: bad characters and unterminated strings become
// precise diagnostics (and are neutralised so the parser does not report them again), and
// nesting deeper than kMaxNesting is rejected so that no recursive pass can overflow the stack.

#include "culture/diagnostics/diagnostic.h"

#include <antlr4-runtime.h>

namespace culture::syntax {

// Returns false when the input must not be parsed (nesting too deep).
bool check_tokens(antlr4::CommonTokenStream& tokens, const antlr4::dfa::Vocabulary& vocabulary,
                  const diagnostics::SourceFile& file, diagnostics::FileId id,
                  diagnostics::Diagnostics& diags);

} // namespace culture::syntax
