#pragma once
// The compiler's public API: a .culture file (or text) in, a model::Culture and diagnostics out.
//
//   source ─parse─> AST ─check─> culture IR ─codegen─> model::Culture (+ expansion, bytecode)
//
// Compilation never throws on bad input and never stops at the first error: every diagnostic
// it finds is in CompileOutput::diagnostics, and `culture` is set only when there were no
// errors (warnings do not block it).

#include "culture/diagnostics/diagnostic.h"
#include "culture/diagnostics/source.h"
#include "culture/ir/culture_ir.h"
#include "culture/model/culture.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace culture::compiler {

using diagnostics::Diagnostic;
using diagnostics::Severity;
using diagnostics::SourceManager;
using diagnostics::SourceRange;

struct CompileOptions {
    // Folders searched for `import a.b` (as a/b.culture), in order. The compiler then searches
    // $CULTURE_PATH (colon-separated) and last the stdlib folder
    // (share/culture/stdlib beside the executable: culture/base/resources.h).
    std::vector<std::filesystem::path> import_paths;
    bool use_environment_path = true; // read $CULTURE_PATH
    bool use_stdlib = true;           // append the stdlib folder
    // The text of an imported module's file when the caller holds a newer one (the editor's
    // unsaved buffers); unset or nullopt: the file on disk.
    std::function<std::optional<std::string>(const std::filesystem::path&)> read_module;
    bool warnings = true; // run the W0xx analyses
    // A module file is checked alone (its declarations and imports; CompileOutput::module)
    // instead of being E010: `culture check` and the language server. It gives no culture.
    bool allow_module = false;
    std::size_t max_errors = 100; // stop collecting errors beyond this many
    // Text dumps for `culture dump`: filled into CompileOutput when asked for.
    bool dump_ast = false;
    bool dump_ir = false;
};

struct CompileOutput {
    std::optional<model::Culture> culture; // set iff there were no errors
    std::vector<Diagnostic> diagnostics;   // errors and warnings, in the order found
    SourceManager sources;                 // every file read (the main one is FileId 0)
    std::string ast_dump;                  // when CompileOptions::dump_ast (even on errors)
    std::string ir_dump;                   // when CompileOptions::dump_ir and checking passed
    // The source text of each chunk's verifier, in chunk order, when `culture` is set (empty for
    // the constant true of a missing hypothesis; a template's verifier is the template's text).
    // Only compiling from source knows it: model::Culture and .cbin files keep no source.
    std::vector<std::string> verifier_sources;
    // A module file checked alone (CompileOptions::allow_module) without errors: what it holds.
    struct Module {
        std::string name; // "std.compare"
        std::size_t types = 0, helpers = 0, templates = 0;
    };
    std::optional<Module> module;
    // The culture's `expect` declarations, checked, when `culture` is set (compiler/expect
    // evaluates them), and the range of each argument's name (ArgumentId order), for notes.
    std::vector<ir::Expectation> expectations;
    std::vector<SourceRange> argument_ranges;

    bool ok() const { return culture.has_value(); }
    std::size_t error_count() const;
    std::size_t warning_count() const;
    // Every diagnostic as `file:line:col: error[E021]: message` + source line + carets + notes.
    std::string render(bool color = false) const;
};

// Compiles a file; a file that cannot be read gives E006.
CompileOutput compile_file(const std::filesystem::path& path, const CompileOptions& options = {});
// Compiles text; display_name is used in diagnostics and as Culture::source_path. Imports are
// resolved against options.import_paths (and the defaults), not against display_name's folder.
CompileOutput compile_source(std::string_view text, std::string_view display_name,
                             const CompileOptions& options = {});

// The folders an import is searched in, for these options (what compile_file uses).
std::vector<std::filesystem::path> import_search_path(const CompileOptions& options);

} // namespace culture::compiler
