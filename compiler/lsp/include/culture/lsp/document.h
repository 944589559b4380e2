#pragma once
// One document analysed exactly as the language server analyses an open file (diagnostics with
// ranges, failed expectations among them, hover), without the protocol: for embedders that
// speak their own (`culture serve`'s check and hover ops, the playground).

#include "culture/compiler/compile.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace culture::lsp {

struct Analysis;
class Workspace;

class DocumentSession {
  public:
    explicit DocumentSession(std::vector<std::filesystem::path> import_paths);
    ~DocumentSession();
    DocumentSession(const DocumentSession&) = delete;
    DocumentSession& operator=(const DocumentSession&) = delete;

    // Replaces the document (named `name` in messages) and analyses it. Returns what
    // textDocument/publishDiagnostics carries: LSP diagnostics (0-based lines, UTF-16 columns).
    nlohmann::json update(const std::string& name, std::string text);
    // textDocument/hover at a 0-based line and UTF-16 column of the document: {contents, range}
    // or null. Null before the first update.
    nlohmann::json hover(std::uint32_t line, std::uint32_t character) const;
    // textDocument/completion at a 0-based line and UTF-16 column of the document: the
    // language server's CompletionList (keywords, the culture's names, modules to import).
    // Null before the first update.
    nlohmann::json completion(std::uint32_t line, std::uint32_t character) const;
    // textDocument/definition there: a Location ({uri, range}; the document's uri is
    // "untitled:NAME", a module's a file: URI) or null.
    nlohmann::json definition(std::uint32_t line, std::uint32_t character) const;
    // The compilation of the last update (its culture when there were no errors); null before.
    const compiler::CompileOutput* output() const;

  private:
    std::unique_ptr<Workspace> workspace_;
    std::string uri_;
    std::int64_t version_ = 0;
    std::shared_ptr<const Analysis> analysis_;
};

} // namespace culture::lsp
