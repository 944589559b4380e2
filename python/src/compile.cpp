// culture._culture.compile_file / compile_text / load_cbin: the compiler's output as Python data.
// The package's culture.compile() (culture/__init__.py) picks one, raises CompileError on errors
// and keeps the warnings on the Culture.

#include "culture/compiler/compile.h"

#include "bindings.h"
#include "culture/model/serialize.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

namespace culture::python {

namespace {

using diagnostics::Diagnostic;
using diagnostics::SourceManager;
using diagnostics::SourceRange;

std::string_view severity_name(diagnostics::Severity severity) {
    switch (severity) {
    case diagnostics::Severity::Error:
        return "error";
    case diagnostics::Severity::Warning:
        return "warning";
    case diagnostics::Severity::Note:
        return "note";
    }
    return "error";
}

// file, line, column of a range's start (None each without a range).
void add_place(py::dict& out, const SourceManager& sources, const SourceRange& range,
               bool has_range) {
    if (!has_range || range.file >= sources.size()) {
        out["file"] = py::none();
        out["line"] = py::none();
        out["column"] = py::none();
        return;
    }
    const diagnostics::SourceFile& file = sources.file(range.file);
    const diagnostics::LineColumn at = file.line_column(range.begin);
    out["file"] = file.name();
    out["line"] = at.line;
    out["column"] = at.column;
}

py::dict diagnostic_dict(const Diagnostic& d, const SourceManager& sources) {
    py::dict out;
    out["severity"] = severity_name(d.severity);
    out["code"] = diagnostics::code_name(d.code);
    out["message"] = d.message;
    add_place(out, sources, d.range, d.has_range);
    py::list notes;
    for (const diagnostics::Note& note : d.notes) {
        py::dict n;
        n["message"] = note.message;
        add_place(n, sources, note.range, note.has_range);
        notes.append(n);
    }
    out["notes"] = notes;
    out["rendered"] = diagnostics::render(d, sources, false);
    return out;
}

// (culture or None, [diagnostic dicts]) from a compilation.
py::tuple result_of(compiler::CompileOutput out) {
    py::list diagnostics;
    for (const Diagnostic& d : out.diagnostics) {
        diagnostics.append(diagnostic_dict(d, out.sources));
    }
    py::object culture = py::none();
    if (out.culture) {
        culture = py::cast(std::make_shared<CultureHandle>(std::move(*out.culture),
                                                           std::move(out.verifier_sources)));
    }
    return py::make_tuple(culture, diagnostics);
}

// The options of one compilation: `include` folders first, then $CULTURE_PATH, then `stdlib`
// (the package's copy when installed) or the build's stdlib folder when None.
compiler::CompileOptions options_for(const std::vector<std::filesystem::path>& include,
                                     const std::optional<std::filesystem::path>& stdlib) {
    compiler::CompileOptions options;
    options.import_paths = include;
    if (stdlib) {
        options.use_stdlib = false;
        options.import_paths = compiler::import_search_path(options);
        options.import_paths.push_back(*stdlib);
        options.use_environment_path = false;
    }
    return options;
}

} // namespace

void bind_compile(py::module_& m) {
    m.def(
        "compile_file",
        [](const std::filesystem::path& path, const std::vector<std::filesystem::path>& include,
           const std::optional<std::filesystem::path>& stdlib) {
            compiler::CompileOutput out;
            {
                py::gil_scoped_release unlocked;
                out = compiler::compile_file(path, options_for(include, stdlib));
            }
            return result_of(std::move(out));
        },
        py::arg("path"), py::arg("include"), py::arg("stdlib"),
        "Compiles a .culture file: (Culture or None, [diagnostic dicts]).");
    m.def(
        "compile_text",
        [](const std::string& text, const std::string& name,
           const std::vector<std::filesystem::path>& include,
           const std::optional<std::filesystem::path>& stdlib) {
            compiler::CompileOutput out;
            {
                py::gil_scoped_release unlocked;
                out = compiler::compile_source(text, name, options_for(include, stdlib));
            }
            return result_of(std::move(out));
        },
        py::arg("text"), py::arg("name"), py::arg("include"), py::arg("stdlib"),
        "Compiles culture source text: (Culture or None, [diagnostic dicts]).");
    m.def(
        "load_cbin",
        [](const std::filesystem::path& path) -> py::tuple {
            auto loaded = model::load(path);
            if (auto* error = std::get_if<model::LoadError>(&loaded)) {
                py::dict d;
                d["severity"] = "error";
                d["code"] = py::none();
                d["message"] = error->message;
                d["file"] = path.string();
                d["line"] = py::none();
                d["column"] = py::none();
                d["notes"] = py::list();
                d["rendered"] = path.string() + ": error: " + error->message + "\n";
                py::list diagnostics;
                diagnostics.append(d);
                return py::make_tuple(py::none(), diagnostics);
            }
            auto handle = std::make_shared<CultureHandle>(
                std::get<model::Culture>(std::move(loaded)), std::vector<std::string>{});
            return py::make_tuple(py::cast(handle), py::list());
        },
        py::arg("path"), "Loads a compiled .cbin: (Culture or None, [diagnostic dicts]).");
    m.def("looks_compiled", &model::looks_compiled, py::arg("path"),
          "Whether a file is a compiled .cbin (by its magic bytes).");
}

} // namespace culture::python
