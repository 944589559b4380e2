// culture test FILE: compile a culture and evaluate its expectations (`expect ...`,
// grammar/README.md "Expectations"). A failure is printed as E074 at its declaration: what was
// expected, what happened, the deciding argument (a note at its declaration) and the shortest
// explanation of why. Exit 0 when every expectation holds, 1 when one fails or the culture does
// not compile.
#include "commands.h"
#include "compile_support.h"
#include "culture/expect/expect.h"
#include "culture/explain/explain.h"

#include <fmt/format.h>
#include <unistd.h>

namespace culture::driver {

void register_test(CLI::App& app, Context& ctx) {
    auto* cmd = app.add_subcommand(
        "test", "Check a culture's expectations (`expect ...`): exit 0 when all hold, 1 when "
                "one fails");
    auto file = std::make_shared<std::string>();
    auto verbose = std::make_shared<bool>(false);
    cmd->add_option("file", *file, "The .culture file")->required();
    cmd->add_flag("-v,--verbose", *verbose, "Also list the expectations that hold");
    add_import_option(cmd, ctx);
    cmd->callback([&ctx, file, verbose] {
        compiler::CompileOptions options = compile_options(ctx);
        options.warnings = false; // `culture check` reports them
        const compiler::CompileOutput out = compiler::compile_file(*file, options);
        if (!out.ok()) {
            print_diagnostics(out);
            ctx.exit_code = 1;
            return;
        }
        const expect::Report report = expect::run(out);
        const bool color = isatty(fileno(stdout)) != 0;
        for (const expect::Result& r : report.results) {
            if (r.passed) {
                if (*verbose) {
                    fmt::print("ok   {}: {}\n", r.expectation->range.file == 0 ? *file : "",
                               r.expectation->text);
                }
                continue;
            }
            fmt::print("{}", diagnostics::render(expect::diagnostic(out, r), out.sources, color));
            fmt::print("{}", r.why);
        }
        const std::size_t n = report.results.size();
        using explain::count_phrase;
        if (n == 0) {
            fmt::print("{}: no expectations (write `expect A vs B: A wins`; grammar/README.md)\n",
                       *file);
        } else {
            fmt::print("{}: {}, {} passed, {} failed\n", *file,
                       count_phrase(n, "expectation", "expectations"), n - report.failed,
                       report.failed);
        }
        ctx.exit_code = report.failed > 0 ? 1 : 0;
    });
}

} // namespace culture::driver
