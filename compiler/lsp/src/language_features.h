#pragma once
// The language features, each a plain function from a document's analysis to the JSON of the
// LSP answer (clangd's split: the protocol layer in server.cpp, the features here).

#include "text.h"
#include "workspace.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace culture::lsp {

// textDocument/publishDiagnostics' `diagnostics`: every diagnostic of the compilation, notes as
// related information (also into modules).
nlohmann::json diagnostics_of(const Analysis& analysis);
// textDocument/hover: markdown, or null when nothing is under the cursor.
nlohmann::json hover(const Analysis& analysis, Position at);
// textDocument/definition: a Location, or null.
nlohmann::json definition(const Analysis& analysis, Position at,
                          const std::vector<std::filesystem::path>& search_path);
// textDocument/completion: a CompletionList.
nlohmann::json completion(const Analysis& analysis, Position at,
                          const std::vector<std::filesystem::path>& search_path);
// textDocument/documentSymbol: DocumentSymbol[] (hierarchical) or SymbolInformation[] (flat)
// for clients without hierarchical support.
nlohmann::json document_symbols(const Analysis& analysis, bool hierarchical);

// Shared by the features: an LSP Range, the text a range covers, a unit's location.
nlohmann::json range_json(const LineIndex& lines, const SourceRange& range);
std::string_view source_text(const Analysis& analysis, const SourceRange& range);
nlohmann::json location_json(const Analysis& analysis, const SourceRange& range);

} // namespace culture::lsp
