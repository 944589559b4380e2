// culture check FILE: compile a culture, or check a module file alone; print every diagnostic,
// exit 0 (no errors) or 1.
#include "commands.h"
#include "compile_support.h"
#include "culture/explain/explain.h"

#include <fmt/format.h>

namespace culture::driver {

void register_check(CLI::App& app, Context& ctx) {
    auto* cmd = app.add_subcommand(
        "check",
        "Type-check a .culture file (a culture, or a module alone) and print its diagnostics "
        "(exit 0 ok, 1 errors)");
    auto file = std::make_shared<std::string>();
    auto werror = std::make_shared<bool>(false);
    auto quiet = std::make_shared<bool>(false);
    cmd->add_option("file", *file, "The .culture file")->required();
    cmd->add_flag("--werror", *werror, "Treat warnings as errors (exit 1 if any)");
    cmd->add_flag("-q,--quiet", *quiet, "Print nothing when there are no diagnostics");
    add_import_option(cmd, ctx);
    cmd->callback([&ctx, file, werror, quiet] {
        compiler::CompileOptions options = compile_options(ctx);
        options.allow_module = true;
        const compiler::CompileOutput out = compiler::compile_file(*file, options);
        print_diagnostics(out);
        const bool failed = !(out.ok() || out.module) || (*werror && out.warning_count() > 0);
        using explain::count_phrase;
        if (!*quiet && out.module) {
            const compiler::CompileOutput::Module& m = *out.module;
            fmt::print("{}: ok (module {}: {}, {}, {}, {})\n", *file, m.name,
                       count_phrase(m.types, "type", "types"),
                       count_phrase(m.helpers, "helper", "helpers"),
                       count_phrase(m.templates, "template", "templates"),
                       count_phrase(out.warning_count(), "warning", "warnings"));
        }
        if (!*quiet && out.ok()) {
            const model::Culture& c = *out.culture;
            fmt::print("{}: ok ({}, {}, {}, {}, {})\n", *file,
                       count_phrase(c.features.size(), "feature", "features"),
                       count_phrase(c.arguments.size(), "argument", "arguments"),
                       count_phrase(c.attacks.size(), "attack", "attacks"),
                       count_phrase(c.nodes.size(), "expanded node", "expanded nodes"),
                       count_phrase(out.warning_count(), "warning", "warnings"));
        }
        ctx.exit_code = failed ? 1 : 0;
    });
}

} // namespace culture::driver
