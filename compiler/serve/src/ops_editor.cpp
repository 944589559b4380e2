// check, hover, test, export: what an editor shows of a culture's text (the language server's
// analyses) and of the loaded culture (its expectations, its expansion in every export format).
#include "culture/expect/expect.h"
#include "culture/export/export.h"
#include "state.h"

#include <fmt/format.h>

namespace culture::serve {

namespace {

// The compilation `test` evaluates: of the request's source, else of the last check.
const compiler::CompileOutput& compiled(Server::State& s, const Json& request,
                                        std::optional<compiler::CompileOutput>& storage) {
    if (field(request, "source") != nullptr) {
        compiler::CompileOptions options;
        options.import_paths = s.options.import_paths;
        options.warnings = false;
        storage =
            compiler::compile_source(string_field(request, "source", true),
                                     string_field(request, "name", false, "<serve>"), options);
        return *storage;
    }
    const compiler::CompileOutput* out = s.document.output();
    if (out == nullptr) {
        throw RequestError{"request", "test takes \"source\", or follows a check request"};
    }
    return *out;
}

// A request's {"line", "character"}: 0-based, UTF-16.
std::pair<std::uint32_t, std::uint32_t> position(const Json& request) {
    constexpr std::int64_t kMax = std::int64_t{1} << 31;
    return {static_cast<std::uint32_t>(integer_field(request, "line", 0, kMax, 0)),
            static_cast<std::uint32_t>(integer_field(request, "character", 0, kMax, 0))};
}

} // namespace

// {"source", "name"}: the diagnostics the language server publishes for that text, and, when
// it compiles, the culture loaded as by compile (with errors, the previous one stays loaded).
Json op_check(Server::State& s, const Json& request) {
    const std::string name = string_field(request, "name", false, "playground.culture");
    const Json diagnostics = s.document.update(name, string_field(request, "source", true));
    const compiler::CompileOutput& out = *s.document.output();
    Json answer = {{"diagnostics", diagnostics},
                   {"errors", out.error_count()},
                   {"warnings", out.warning_count()},
                   {"loaded", out.ok()}};
    if (out.ok()) {
        answer.update(s.load(*out.culture));
        s.loaded->verifier_sources = out.verifier_sources;
    }
    return answer;
}

// {"line", "character"} (0-based, UTF-16) in the text of the last check: {"hover": LSP Hover
// or null}.
Json op_hover(Server::State& s, const Json& request) {
    const auto [line, character] = position(request);
    return {{"hover", Json(s.document.hover(line, character))}};
}

// {"line", "character"} as hover: {"completion": the language server's CompletionList at that
// place of the text of the last check, or null before one}.
Json op_complete(Server::State& s, const Json& request) {
    const auto [line, character] = position(request);
    return {{"completion", Json(s.document.completion(line, character))}};
}

// {"line", "character"} as hover: {"definition": the language server's Location of what is
// named there (the document's uri "untitled:NAME", a module's file: URI), or null}.
Json op_definition(Server::State& s, const Json& request) {
    const auto [line, character] = position(request);
    return {{"definition", Json(s.document.definition(line, character))}};
}

// The expectations (`expect ...`) as `culture test` evaluates them.
Json op_test(Server::State& s, const Json& request) {
    std::optional<compiler::CompileOutput> storage;
    const compiler::CompileOutput& out = compiled(s, request, storage);
    if (!out.ok()) {
        throw RequestError{"compile", out.render(false)};
    }
    const expect::Report report = expect::run(out);
    Json results = Json::array();
    for (const expect::Result& r : report.results) {
        const diagnostics::SourceRange& at = r.expectation->range;
        results.push_back({{"text", r.expectation->text},
                           {"line", out.sources.file(at.file).line_column(at.begin).line},
                           {"passed", r.passed},
                           {"expected", r.expected},
                           {"happened", r.happened},
                           {"why", r.why}});
    }
    return {{"expectations", results},
            {"passed", report.results.size() - report.failed},
            {"failed", report.failed}};
}

// {"format"}: the loaded culture as `culture export --format F` writes it, or "af" for `culture
// dump --af` (the base culture, then every expanded node).
Json op_export(Server::State& s, const Json& request) {
    Loaded& l = s.culture();
    const std::string name = string_field(request, "format", false, "json");
    if (name == "af") {
        return {{"format", name}, {"text", exporter::write_af(l.culture)}};
    }
    const std::optional<exporter::Format> format = exporter::parse_format(name);
    if (!format) {
        throw RequestError{"request", fmt::format("\"format\": unknown format '{}' (i23, apx, "
                                                  "dot, json, tgf, graphml, node-link, af)",
                                                  name)};
    }
    const std::string text =
        *format == exporter::Format::Json
            ? exporter::write_json(l.culture,
                                   l.verifier_sources.empty() ? nullptr : &l.verifier_sources)
            : exporter::write(l.culture, *format);
    return {{"format", name}, {"text", text}};
}

} // namespace culture::serve
