// `culture lsp`: the Language Server Protocol server on stdin/stdout (compiler/lsp).
#include "commands.h"
#include "compile_support.h"
#include "culture/lsp/server.h"
#include "culture/version.h"

#include <iostream>

namespace culture::driver {

void register_lsp(CLI::App& app, Context& ctx) {
    auto* cmd = app.add_subcommand("lsp", "Language Server Protocol server for editors, on "
                                          "stdin/stdout (diagnostics, hover, definition, "
                                          "completion, symbols)");
    auto max_bytes = std::make_shared<std::size_t>(std::size_t{64} << 20);
    cmd->add_option("--max-message-bytes", *max_bytes,
                    "Largest message accepted; larger ones are skipped with an error on stderr")
        ->capture_default_str();
    add_import_option(cmd, ctx);
    cmd->callback([&ctx, max_bytes] {
        lsp::ServerOptions options;
        for (const std::string& folder : ctx.import_paths) {
            options.import_paths.emplace_back(folder);
        }
        options.max_message_bytes = *max_bytes;
        options.version = kVersion;
        std::ios::sync_with_stdio(false);
        ctx.exit_code = lsp::serve(std::cin, std::cout, std::cerr, options);
    });
}

} // namespace culture::driver
