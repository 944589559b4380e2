// load_culture: a .cbin (recognised by its magic) is loaded, anything else is compiled.
#include "commands.h"
#include "compile_support.h"
#include "culture/model/serialize.h"

#include <cstdio>
#include <fmt/format.h>
#include <unistd.h>

namespace culture::driver {

compiler::CompileOptions compile_options(const Context& ctx) {
    compiler::CompileOptions options;
    for (const std::string& folder : ctx.import_paths) {
        options.import_paths.emplace_back(folder);
    }
    return options;
}

void add_import_option(CLI::App* cmd, Context& ctx) {
    // One folder per -I: a vector option would otherwise also take the words after its value
    // (CLI11's allow_extra_args), so `play -I lib f.culture --pro a` lost the file. Values
    // append, so `culture -I a play -I b` searches a, then b (a plain vector option would
    // replace the first with the second).
    cmd->add_option_function<std::string>(
           "-I,--import-path",
           [&ctx](const std::string& folder) { ctx.import_paths.push_back(folder); },
           "Extra folder searched for imported modules (before $CULTURE_PATH and the stdlib); "
           "repeat -I for several")
        ->type_name("DIR")
        ->expected(1)
        ->allow_extra_args(false)
        ->trigger_on_parse()
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void print_diagnostics(const compiler::CompileOutput& out) {
    if (!out.diagnostics.empty()) {
        fmt::print(stderr, "{}", out.render(isatty(fileno(stderr)) != 0));
    }
}

std::optional<model::Culture> load_culture(const std::filesystem::path& path, const Context& ctx,
                                           std::vector<std::string>* verifier_sources,
                                           bool warnings) {
    if (model::looks_compiled(path)) {
        auto loaded = model::load(path);
        if (auto* error = std::get_if<model::LoadError>(&loaded)) {
            fmt::print(stderr, "{}: error: {}\n", path.string(), error->message);
            return std::nullopt;
        }
        return std::get<model::Culture>(std::move(loaded));
    }
    compiler::CompileOptions options = compile_options(ctx);
    options.warnings = warnings;
    compiler::CompileOutput out = compiler::compile_file(path, options);
    print_diagnostics(out);
    if (verifier_sources != nullptr) {
        *verifier_sources = std::move(out.verifier_sources);
    }
    return std::move(out.culture);
}

} // namespace culture::driver
