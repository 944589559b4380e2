// Compiler diagnostics as LSP diagnostics. The compiler's ranges are byte offsets into the
// files of its SourceManager (the document is FileId 0, imported modules follow); positions
// become UTF-16 columns of each file's own text.
#include "language_features.h"

#include <algorithm>
#include <map>

namespace culture::lsp {

namespace {

int severity_of(diagnostics::Severity s) {
    switch (s) {
    case diagnostics::Severity::Error:
        return 1;
    case diagnostics::Severity::Warning:
        return 2;
    case diagnostics::Severity::Note:
        return 3;
    }
    return 1;
}

// Line indexes of the compilation's files, made when a range in the file is first converted.
class Files {
  public:
    Files(const Analysis& analysis) : analysis_(analysis) {}
    const LineIndex& lines(diagnostics::FileId id) {
        auto it = lines_.find(id);
        if (it == lines_.end()) {
            it = lines_.emplace(id, LineIndex(analysis_.output.sources.file(id).text())).first;
        }
        return it->second;
    }
    std::string uri(diagnostics::FileId id) const {
        return id == 0 ? analysis_.units[0].uri
                       : uri_of_path(normal_path(analysis_.output.sources.file(id).name()));
    }
    nlohmann::json location(const SourceRange& range) {
        return {{"uri", uri(range.file)}, {"range", range_json(lines(range.file), range)}};
    }

  private:
    const Analysis& analysis_;
    std::map<diagnostics::FileId, LineIndex> lines_;
};

// Where in the document a diagnostic inside a module is shown: the import that brought the
// module in (the compiler places errors of a template's use at the use already; what remains
// is a module that does not parse or is not the module it claims to be).
SourceRange anchor_in_document(const Analysis& analysis, const std::filesystem::path& module) {
    const std::vector<syntax::ImportDecl>& imports = analysis.units[0].ast.imports;
    for (std::size_t u = 1; u < analysis.units.size(); ++u) {
        if (analysis.units[u].path != module) {
            continue;
        }
        for (const syntax::ImportDecl& i : imports) {
            if (i.module == analysis.units[u].module) {
                return i.range;
            }
        }
        // Imported through another module: the document's first import starts the chain.
        return imports.empty() ? SourceRange{0, 0, 0} : imports.front().range;
    }
    return {0, 0, 0};
}

} // namespace

nlohmann::json diagnostics_of(const Analysis& analysis) {
    Files files(analysis);
    nlohmann::json out = nlohmann::json::array();
    for (const compiler::Diagnostic& d : analysis.output.diagnostics) {
        nlohmann::json related = nlohmann::json::array();
        std::string message = d.message;
        SourceRange range{0, 0, 0};
        const diagnostics::Note* at_import = nullptr; // the compiler's note at the import
        if (d.has_range && d.range.file == 0) {
            range = d.range;
        } else if (d.has_range) {
            // Inside a module: shown at the import that brought it in, pointing there. The
            // compiler names that import in a note when it knows it (a declaration of the
            // module checked on its own).
            const std::filesystem::path module =
                normal_path(analysis.output.sources.file(d.range.file).name());
            auto in_document = std::find_if(d.notes.begin(), d.notes.end(), [](const auto& n) {
                return n.has_range && n.range.file == 0;
            });
            at_import = in_document == d.notes.end() ? nullptr : &*in_document;
            range = at_import ? at_import->range : anchor_in_document(analysis, module);
            related.push_back({{"location", files.location(d.range)},
                               {"message", "the error is here, in " + module.filename().string()}});
        }
        for (const diagnostics::Note& note : d.notes) {
            if (&note == at_import) {
                continue; // the diagnostic is shown there
            }
            if (note.has_range) {
                related.push_back(
                    {{"location", files.location(note.range)}, {"message", note.message}});
            } else {
                message += "\nnote: " + note.message;
            }
        }
        nlohmann::json diagnostic = {{"range", range_json(files.lines(0), range)},
                                     {"severity", severity_of(d.severity)},
                                     {"code", std::string(diagnostics::code_name(d.code))},
                                     {"source", "culture"},
                                     {"message", message}};
        if (!related.empty()) {
            diagnostic["relatedInformation"] = std::move(related);
        }
        out.push_back(std::move(diagnostic));
    }
    return out;
}

} // namespace culture::lsp
