#include "workspace.h"

#include "culture/expect/expect.h"
#include "culture/sema/module_path.h"
#include "culture/syntax/parse.h"

#include <fstream>
#include <sstream>

namespace culture::lsp {

std::filesystem::path normal_path(const std::filesystem::path& path) {
    std::error_code ec;
    std::filesystem::path out = std::filesystem::weakly_canonical(path, ec);
    if (ec) {
        out = std::filesystem::absolute(path, ec).lexically_normal();
    }
    return out;
}

std::vector<std::string> Workspace::open(const std::string& uri, std::string text,
                                         std::int64_t version) {
    Document& doc = documents_[uri];
    doc.uri = uri;
    const std::filesystem::path path = path_of_uri(uri);
    doc.path = path.empty() ? path : normal_path(path);
    doc.text = std::move(text);
    doc.version = version;
    return touched(uri);
}

std::vector<std::string> Workspace::change(const std::string& uri, std::string text,
                                           std::int64_t version) {
    auto it = documents_.find(uri);
    if (it == documents_.end()) {
        return open(uri, std::move(text), version); // a change without an open: treat as one
    }
    it->second.text = std::move(text);
    it->second.version = version;
    return touched(uri);
}

std::vector<std::string> Workspace::close(const std::string& uri) {
    std::vector<std::string> out = touched(uri);
    documents_.erase(uri);
    return out;
}

std::vector<std::string> Workspace::touched(const std::string& uri) {
    std::vector<std::string> out{uri};
    const auto it = documents_.find(uri);
    const std::filesystem::path path =
        it == documents_.end() ? std::filesystem::path() : it->second.path;
    for (auto& [other_uri, doc] : documents_) {
        const bool reads = !path.empty() && doc.analysis && doc.analysis->reads.count(path) > 0;
        if (other_uri == uri || reads) {
            doc.analysis.reset();
            if (other_uri != uri) {
                out.push_back(other_uri);
            }
        }
    }
    return out;
}

const Document* Workspace::find(const std::string& uri) const {
    const auto it = documents_.find(uri);
    return it == documents_.end() ? nullptr : &it->second;
}

std::vector<std::string> Workspace::uris() const {
    std::vector<std::string> out;
    for (const auto& entry : documents_) {
        out.push_back(entry.first);
    }
    return out;
}

std::shared_ptr<const Analysis> Workspace::analysis(const std::string& uri) {
    const auto it = documents_.find(uri);
    if (it == documents_.end()) {
        return nullptr;
    }
    if (!it->second.analysis) {
        it->second.analysis = analyse(it->second);
    }
    return it->second.analysis;
}

std::vector<std::filesystem::path> Workspace::search_path() const {
    compiler::CompileOptions options;
    options.import_paths = import_paths_;
    return compiler::import_search_path(options);
}

std::optional<std::string> Workspace::unsaved(const std::filesystem::path& path) const {
    const std::filesystem::path wanted = normal_path(path);
    for (const auto& entry : documents_) {
        if (entry.second.path == wanted) {
            return entry.second.text;
        }
    }
    return std::nullopt;
}

namespace {

std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

Unit make_unit(std::filesystem::path path, std::string uri, std::string text,
               diagnostics::FileId id) {
    Unit unit;
    unit.path = std::move(path);
    unit.uri = std::move(uri);
    unit.file = std::make_unique<diagnostics::SourceFile>(unit.path.string(), std::move(text));
    unit.lines = std::make_unique<LineIndex>(unit.file->text());
    diagnostics::Diagnostics ignored; // the compilation reports them
    unit.ast = syntax::parse(*unit.file, id, ignored);
    return unit;
}

} // namespace

std::shared_ptr<const Analysis> Workspace::analyse(const Document& doc) const {
    auto out = std::make_shared<Analysis>();
    compiler::CompileOptions options;
    options.import_paths = import_paths_;
    std::set<std::filesystem::path>& reads = out->reads;
    options.read_module = [this, &reads](const std::filesystem::path& path) {
        reads.insert(normal_path(path));
        return unsaved(path);
    };
    const std::string name = doc.path.empty() ? doc.uri : doc.path.string();
    options.allow_module = true; // a module is checked alone, as by `culture check`
    out->output = compiler::compile_source(doc.text, name, options);
    options.read_module = nullptr;
    // Failed expectations (`expect ...`) are shown as `culture test` reports them, with the
    // explanation of what happened in the message.
    for (const expect::Result& r : expect::run(out->output).results) {
        if (!r.passed) {
            diagnostics::Diagnostic d = expect::diagnostic(out->output, r);
            d.message += "\n" + r.why;
            out->output.diagnostics.push_back(std::move(d));
        }
    }

    out->units.push_back(make_unit(doc.path, doc.uri, doc.text, 0));
    out->is_module = out->units[0].ast.kind == syntax::Module::Kind::Module;
    // The modules it imports, transitively, each once, found as the compiler finds them.
    const std::vector<std::filesystem::path> search = search_path();
    std::set<std::string> seen;
    for (std::size_t u = 0; u < out->units.size(); ++u) {
        std::vector<std::string> modules; // copied: adding units moves the ASTs
        for (const syntax::ImportDecl& import : out->units[u].ast.imports) {
            modules.push_back(import.module);
        }
        for (const std::string& module : modules) {
            if (module.empty() || !seen.insert(module).second) {
                continue;
            }
            const std::filesystem::path found = sema::find_module(module, search);
            if (found.empty()) {
                continue;
            }
            const std::filesystem::path path = normal_path(found);
            std::optional<std::string> text = unsaved(path);
            const auto id = static_cast<diagnostics::FileId>(out->units.size());
            out->units.push_back(
                make_unit(path, uri_of_path(path), text ? *text : read_file(path), id));
            out->units.back().module = module;
        }
    }
    for (std::size_t u = 0; u < out->units.size(); ++u) {
        out->index.add_unit(out->units[u].ast, static_cast<diagnostics::FileId>(u));
    }
    return out;
}

} // namespace culture::lsp
