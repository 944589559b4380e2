#pragma once
// AST -> culture IR: loads imported modules, resolves names, checks types, expands helpers and
// templates, generates the attack relation, and (when asked) runs the warning analyses. Errors
// are collected, never thrown; the IR is returned only when there were none.

#include "culture/diagnostics/diagnostic.h"
#include "culture/ir/culture_ir.h"
#include "culture/syntax/ast.h"

#include <filesystem>
#include <optional>
#include <vector>

namespace culture::sema {

struct CheckOptions {
    std::vector<std::filesystem::path> import_path; // folders searched for `import a.b`
    bool warnings = true;
};

std::optional<ir::Culture> check(const syntax::Module& main, diagnostics::SourceManager& sources,
                                 diagnostics::Diagnostics& diags, const CheckOptions& options);

} // namespace culture::sema
