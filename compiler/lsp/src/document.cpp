#include "culture/lsp/document.h"

#include "language_features.h"
#include "workspace.h"

namespace culture::lsp {

DocumentSession::DocumentSession(std::vector<std::filesystem::path> import_paths)
    : workspace_(std::make_unique<Workspace>(std::move(import_paths))) {}

DocumentSession::~DocumentSession() = default;

nlohmann::json DocumentSession::update(const std::string& name, std::string text) {
    // Not a file: URI, so nothing is read from disk for the document itself (its imports are
    // found on the search path, as by the compiler).
    const std::string uri = "untitled:" + name;
    if (!uri_.empty()) {
        workspace_->close(uri_);
    }
    uri_ = uri;
    workspace_->open(uri_, std::move(text), ++version_);
    analysis_ = workspace_->analysis(uri_);
    return diagnostics_of(*analysis_);
}

nlohmann::json DocumentSession::hover(std::uint32_t line, std::uint32_t character) const {
    return analysis_ ? lsp::hover(*analysis_, Position{line, character}) : nlohmann::json(nullptr);
}

nlohmann::json DocumentSession::completion(std::uint32_t line, std::uint32_t character) const {
    return analysis_
               ? lsp::completion(*analysis_, Position{line, character}, workspace_->search_path())
               : nlohmann::json(nullptr);
}

nlohmann::json DocumentSession::definition(std::uint32_t line, std::uint32_t character) const {
    return analysis_
               ? lsp::definition(*analysis_, Position{line, character}, workspace_->search_path())
               : nlohmann::json(nullptr);
}

const compiler::CompileOutput* DocumentSession::output() const {
    return analysis_ ? &analysis_->output : nullptr;
}

} // namespace culture::lsp
