#pragma once
// Source text -> AST. Syntax errors become diagnostics (E001-E007); the returned module holds
// whatever could be built, so later passes can still report what they find.

#include "culture/diagnostics/diagnostic.h"
#include "culture/syntax/ast.h"

namespace culture::syntax {

// Deeper nesting than this (brackets, prefix operators, `if`) is rejected with E004 before the
// parser runs, so neither ANTLR nor our recursive passes can overflow the stack.
inline constexpr int kMaxNesting = 200;
// Expression trees taller than this (long operator chains included) are rejected with E004, so
// that every later pass may recurse over expressions.
inline constexpr std::uint32_t kMaxExprHeight = 1000;

Module parse(const diagnostics::SourceFile& file, FileId id, diagnostics::Diagnostics& diags);

// A readable dump of the AST, one node per line with its line:column (`culture dump --ast`).
std::string dump_ast(const Module& module, const diagnostics::SourceFile& file);

} // namespace culture::syntax
