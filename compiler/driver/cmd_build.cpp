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
        // The language's limits (attacks, verifier operations, agents' values) each keep a .cbin
        // under what a .cbin may be when read back (io::kMaxInputBytes); a culture near several
        // of them at once, or with very long names and sentences, could still pass it. Refused
        // here rather than written for `play` to refuse.
        const std::vector<std::uint8_t> bytes = model::serialize(*out.culture);
        if (bytes.size() > io::kMaxInputBytes) {
            fmt::print(stderr,
                       "culture build: error: {}: the compiled culture would be {} bytes, more "
                       "than the {} MiB a .cbin may be (the input limit), with {} attacks, {} "
                       "bytes of verifier code and {} agents; nothing written\n",
                       *file, bytes.size(), io::kMaxInputBytes >> 20, out.culture->attacks.size(),
                       out.culture->code.size(), out.culture->agents.size());
            ctx.exit_code = 1;
            return;
        }
        if (auto error =
                io::write_file(target, std::string_view(reinterpret_cast<const char*>(bytes.data()),
                                                        bytes.size()))) {
            fmt::print(stderr, "culture build: error: {}\n", error->message);
            ctx.exit_code = 2;
            return;
        }
        ctx.exit_code = 0;
    });
}

} // namespace culture::driver
