// The pipeline: parse -> check (AST -> IR) -> codegen (IR -> model::Culture) -> the population's
// checks. Each stage appends to one Diagnostics list. A check runs when what it reads is sound
// (sema::Soundness): independent findings are all reported in one run, and one mistake is
// reported once rather than as a cascade.
#include "culture/compiler/compile.h"

#include "culture/base/resources.h"
#include "culture/codegen/generate.h"
#include "culture/dialogue/strategy.h"
#include "culture/io/file.h"
#include "culture/model/serialize.h"
#include "culture/sema/check.h"
#include "culture/syntax/parse.h"
#include "population_check.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fmt/format.h>
#include <tuple>

namespace culture::compiler {

std::size_t CompileOutput::error_count() const {
    std::size_t n = 0;
    for (const Diagnostic& d : diagnostics) {
        n += d.severity == Severity::Error ? 1 : 0;
    }
    return n;
}

std::size_t CompileOutput::warning_count() const {
    std::size_t n = 0;
    for (const Diagnostic& d : diagnostics) {
        n += d.severity == Severity::Warning ? 1 : 0;
    }
    return n;
}

std::string CompileOutput::render(bool color) const {
    return diagnostics::render_all(diagnostics, sources, color);
}

std::vector<std::filesystem::path> import_search_path(const CompileOptions& options) {
    std::vector<std::filesystem::path> path = options.import_paths;
    if (options.use_environment_path) {
        if (const char* env = std::getenv("CULTURE_PATH"); env != nullptr) {
            std::string_view rest(env);
            while (!rest.empty()) {
                const std::size_t colon = rest.find(':');
                const std::string_view folder = rest.substr(0, colon);
                if (!folder.empty()) {
                    path.emplace_back(folder);
                }
                rest = colon == std::string_view::npos ? "" : rest.substr(colon + 1);
            }
        }
    }
    if (options.use_stdlib) {
        path.push_back(base::resource_dir("stdlib"));
    }
    return path;
}

namespace {

// Passes report in the order they run; readers want the order of the file. The "too many
// errors" notice (unplaced) stays last; other unplaced diagnostics come first.
void sort_by_position(std::vector<Diagnostic>& list) {
    auto key = [](const Diagnostic& d) {
        const bool last = d.code == diagnostics::Code::E057;
        return std::tuple{last, d.has_range, d.range.file, d.range.begin};
    };
    std::stable_sort(list.begin(), list.end(),
                     [&](const Diagnostic& a, const Diagnostic& b) { return key(a) < key(b); });
}

// With CULTURE_TIME_PASSES set, each stage's wall time goes to stderr (for profiling).
class PassTimer {
  public:
    PassTimer() : enabled_(std::getenv("CULTURE_TIME_PASSES") != nullptr) {}
    void lap(std::string_view stage) {
        if (!enabled_) {
            return;
        }
        const auto now = std::chrono::steady_clock::now();
        fmt::print(stderr, "culture: {:<10} {:8.2f} ms\n", stage,
                   std::chrono::duration<double, std::milli>(now - last_).count());
        last_ = now;
    }

  private:
    bool enabled_;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

void run(CompileOutput& out, const CompileOptions& options) {
    PassTimer timer;
    diagnostics::Diagnostics diags(options.max_errors);
    const diagnostics::SourceFile& main = out.sources.file(0);
    syntax::Module module = syntax::parse(main, 0, diags);
    timer.lap("parse");
    if (options.dump_ast) {
        out.ast_dump = syntax::dump_ast(module, main);
    }
    // Checking a tree the parser had to repair would report phantom errors; structural errors
    // the builder found (duplicates, misplaced headers) leave a sound tree, so checking goes on.
    const bool syntax_failed =
        std::any_of(diags.all().begin(), diags.all().end(), [](const Diagnostic& d) {
            return d.severity == Severity::Error && d.code >= diagnostics::Code::E001 &&
                   d.code <= diagnostics::Code::E007;
        });
    if (!syntax_failed && !diags.saturated()) {
        sema::CheckOptions check_options;
        check_options.import_path = import_search_path(options);
        check_options.warnings = options.warnings;
        check_options.read_source = options.read_module;
        check_options.allow_module = options.allow_module;
        check_options.strategies = dialogue::strategy_names();
        sema::CheckResult result = sema::check_parts(module, out.sources, diags, check_options);
        std::optional<ir::Culture>& checked = result.culture;
        timer.lap("check");
        if (options.allow_module && module.kind == syntax::Module::Kind::Module &&
            !diags.has_errors()) {
            out.module = {module.name.text, module.types.size(), module.defs.size(),
                          module.templates.size()};
        }
        if (checked && !diags.has_errors()) {
            if (options.dump_ir) {
                out.ir_dump = ir::dump(*checked);
            }
            std::vector<SourceRange> verifier_ranges;
            out.culture = codegen::generate(*checked, out.sources, &verifier_ranges);
            for (const SourceRange& r : verifier_ranges) {
                const std::string& text = out.sources.file(r.file).text();
                out.verifier_sources.push_back(r.end > r.begin && r.end <= text.size()
                                                   ? text.substr(r.begin, r.end - r.begin)
                                                   : std::string());
            }
            out.expectations = std::move(checked->expectations);
            for (const ir::Argument& a : checked->arguments) {
                out.argument_ranges.push_back(a.range);
            }
            timer.lap("codegen");
            check_population(*checked, *out.culture, out.sources, diags, {options.warnings});
            if (diags.has_errors()) {
                out.culture.reset();
            }
            timer.lap("population");
        } else if (checked && result.sound.population && !diags.saturated()) {
            // Errors elsewhere do not hide what the population's checks find in the sound
            // parts (E058 beside an agent's E042, E063 for the other agents); the culture
            // itself is not kept.
            const model::Culture partial = codegen::generate(*checked, out.sources);
            check_population(*checked, partial, out.sources, diags,
                             {options.warnings, result.sound.arguments});
            timer.lap("population");
        }
    }
    out.diagnostics = diags.take();
    sort_by_position(out.diagnostics);
}

} // namespace

CompileOutput compile_source(std::string_view text, std::string_view display_name,
                             const CompileOptions& options) {
    CompileOutput out;
    out.sources.add(std::string(display_name), std::string(text));
    run(out, options);
    return out;
}

CompileOutput compile_file(const std::filesystem::path& path, const CompileOptions& options) {
    auto cannot = [&](std::string message) {
        CompileOutput out;
        out.sources.add(path.string(), "");
        Diagnostic d;
        d.code = diagnostics::Code::E006;
        d.message = std::move(message);
        d.has_range = false;
        out.diagnostics.push_back(std::move(d));
        return out;
    };
    auto text = io::read_file(path);
    if (auto* error = std::get_if<io::Error>(&text)) {
        return cannot(fmt::format("cannot read `{}`: {}", path.string(), error->reason));
    }
    const std::string& source = std::get<std::string>(text);
    if (model::starts_with_magic(source)) {
        return cannot(fmt::format("`{}` is a compiled culture (.cbin), not source: `check`, "
                                  "`build` and `dump` read .culture files",
                                  path.string()));
    }
    return compile_source(source, path.string(), options);
}

} // namespace culture::compiler
