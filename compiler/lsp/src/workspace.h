#pragma once
// The open documents and what the compiler says about them. A document is analysed from its
// buffer (never the file on disk), and so is every module it imports that is open too; the
// analysis is cached until the document or one of the modules it read changes.

#include "culture/compiler/compile.h"
#include "culture/syntax/ast.h"
#include "index.h"
#include "text.h"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace culture::lsp {

// One parsed file: the document (unit 0) or a module it imports.
struct Unit {
    std::filesystem::path path; // absolute
    std::string uri;
    std::string module; // the dotted name it was imported as (empty for the document)
    std::unique_ptr<diagnostics::SourceFile> file; // stable address: lines and ast point in it
    std::unique_ptr<LineIndex> lines;
    syntax::Module ast;
};

struct Analysis {
    compiler::CompileOutput output; // diagnostics and, without errors, the compiled culture
    std::vector<Unit> units;        // the document first, then its modules
    Index index;
    bool is_module = false; // a `module` file: checked through the cultures that import it
    std::set<std::filesystem::path> reads; // the module files the compilation read
};

struct Document {
    std::string uri;
    std::filesystem::path path; // absolute; empty for a URI that is not a file
    std::string text;
    std::int64_t version = 0;
    std::shared_ptr<const Analysis> analysis; // null until asked for, or after a change
};

class Workspace {
  public:
    explicit Workspace(std::vector<std::filesystem::path> import_paths)
        : import_paths_(std::move(import_paths)) {}

    // Each returns the URIs whose diagnostics may have changed (the document itself and the
    // open documents that import it).
    std::vector<std::string> open(const std::string& uri, std::string text, std::int64_t version);
    std::vector<std::string> change(const std::string& uri, std::string text, std::int64_t version);
    std::vector<std::string> close(const std::string& uri);

    const Document* find(const std::string& uri) const;
    // The document's analysis, computed on first use after a change.
    std::shared_ptr<const Analysis> analysis(const std::string& uri);
    // The import search path (what `culture check` uses with the same -I).
    std::vector<std::filesystem::path> search_path() const;
    std::vector<std::string> uris() const;

  private:
    std::vector<std::string> touched(const std::string& uri);
    std::shared_ptr<const Analysis> analyse(const Document& doc) const;
    std::optional<std::string> unsaved(const std::filesystem::path& path) const;

    std::vector<std::filesystem::path> import_paths_;
    std::map<std::string, Document> documents_; // by URI, so every walk is in URI order
};

// The absolute, normalised form of a path (symlinks resolved where the file exists), so that a
// module found on the search path and the same file opened in the editor compare equal.
std::filesystem::path normal_path(const std::filesystem::path& path);

} // namespace culture::lsp
