// culture build FILE -o out.cbin: compile and write the versioned binary culture.
#include "commands.h"
#include "compile_support.h"
#include "culture/io/file.h"
#include "culture/model/serialize.h"

#include <fmt/format.h>

namespace culture::driver {

void register_build(CLI::App& app, Context& ctx) {
    auto* cmd = app.add_subcommand("build", "Compile a .culture file into a .cbin (IR, expansion "
                                            "and bytecode) that the runtime loads");
    auto file = std::make_shared<std::string>();
    auto output = std::make_shared<std::string>();
    cmd->add_option("file", *file, "The .culture file")->required();
    cmd->add_option("-o,--output", *output,
                    "Where to write the compiled culture (default: FILE "
                    "with the extension .cbin)");
    add_import_option(cmd, ctx);
    cmd->callback([&ctx, file, output] {
        const compiler::CompileOutput out = compiler::compile_file(*file, compile_options(ctx));
        print_diagnostics(out);
        if (!out.ok()) {
            ctx.exit_code = 1;
            return;
        }
        std::filesystem::path target = *output;
        if (target.empty()) {
            target = std::filesystem::path(*file).replace_extension(".cbin");
        }
        if (io::same_file(*file, target)) {
            fmt::print(stderr,
                       "culture build: error: the output {} is the input file; refusing "
                       "to overwrite it (give another -o)\n",
                       target.string());
            ctx.exit_code = 2;
            return;
        }
        if (auto error = model::save(*out.culture, target)) {
            fmt::print(stderr, "culture build: error: {}\n", *error);
            ctx.exit_code = 2;
            return;
        }
        ctx.exit_code = 0;
    });
}

} // namespace culture::driver
