#pragma once
// Checks on the token stream before parsing: bad characters and unterminated strings become
// precise diagnostics (and are neutralised so the parser does not report them again), and
// nesting deeper than kMaxNesting is rejected so that no recursive pass can overflow the stack.

#include "culture/diagnostics/diagnostic.h"

#include <antlr4-runtime.h>

namespace culture::syntax {

// The tokens the grammar's `name` rule accepts: IDENT and the contextual keywords (read from
// the parser's ATN, so the list lives in Culture.g4 only).
antlr4::misc::IntervalSet name_tokens(const antlr4::Parser& parser);

// Returns false when the input must not be parsed (nesting too deep). `names` is name_tokens():
// a contextual keyword counts as an operand, and starts an item only where it cannot be a name.
bool check_tokens(antlr4::CommonTokenStream& tokens, const antlr4::dfa::Vocabulary& vocabulary,
                  const antlr4::misc::IntervalSet& names, const diagnostics::SourceFile& file,
                  diagnostics::FileId id, diagnostics::Diagnostics& diags);

} // namespace culture::syntax
