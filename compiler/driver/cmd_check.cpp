// culture check FILE: compile, print every diagnostic, exit 0 (no errors) or 1.
#include "commands.h"
#include "compile_support.h"

#include <fmt/format.h>

namespace culture::driver {

void register_check(CLI::App& app, Context& ctx) {
    auto* cmd = app.add_subcommand(
        "check", "Type-check a .culture file and print its diagnostics (exit 0 ok, 1 errors)");
    auto file = std::make_shared<std::string>();
    auto werror = std::make_shared<bool>(false);
    auto quiet = std::make_shared<bool>(false);
    cmd->add_option("file", *file, "The .culture file")->required();
    cmd->add_flag("--werror", *werror, "Treat warnings as errors (exit 1 if any)");
    cmd->add_flag("-q,--quiet", *quiet, "Print nothing when there are no diagnostics");
    add_import_option(cmd, ctx);
    cmd->callback([&ctx, file, werror, quiet] {
        const compiler::CompileOutput out = compiler::compile_file(*file, compile_options(ctx));
        print_diagnostics(out);
        const bool failed = !out.ok() || (*werror && out.warning_count() > 0);
        if (!*quiet && out.ok()) {
            const model::Culture& c = *out.culture;
            fmt::print("{}: ok ({} features, {} arguments, {} attacks, {} expanded nodes, "
                       "{} warnings)\n",
                       *file, c.features.size(), c.arguments.size(), c.attacks.size(),
                       c.nodes.size(), out.warning_count());
        }
        ctx.exit_code = failed ? 1 : 0;
    });
}

} // namespace culture::driver
