// `culture serve`: a long-running JSON-lines mode for embedding (a ROS node, a game engine,
// another language) without a process per dialogue. One request object per line on standard
// input, one answer object per line on standard output, in order; the culture compiled by the
// last `compile` stays loaded with its tables, strategies and omega oracle. The protocol is in
// compiler/driver/SERVE.md; the answers come from culture_serve (compiler/serve), which the
// playground's WebAssembly module shares. Only the end of input (or `{"op": "quit"}`) stops it.

#include "commands.h"
#include "compile_support.h"
#include "culture/serve/server.h"

#include <cstdio>
#include <fmt/format.h>
#include <string>

namespace culture::driver {

namespace {

int run_serve(const Context& ctx) {
    serve::Options options;
    options.import_paths.assign(ctx.import_paths.begin(), ctx.import_paths.end());
    serve::Server server(options);
    std::string line;
    std::size_t line_number = 0;
    for (;;) {
        line.clear();
        bool too_long = false;
        int c = 0;
        while ((c = std::getchar()) != EOF && c != '\n') {
            if (line.size() < serve::Server::max_line()) {
                line.push_back(static_cast<char>(c));
            } else {
                too_long = true; // read to the end of the line, keep nothing more
            }
        }
        if (c == EOF && line.empty()) {
            return 0;
        }
        ++line_number;
        const serve::Server::Answer answer =
            too_long ? serve::Server::Answer{serve::Server::too_long(line_number)}
                     : server.handle(line, line_number);
        fmt::print("{}\n", answer.line);
        if (std::fflush(stdout) != 0) {
            return 2; // the reader went away
        }
        if (answer.quit || c == EOF) {
            return 0;
        }
    }
}

} // namespace

void register_serve(CLI::App& app, Context& ctx) {
    CLI::App* cmd = app.add_subcommand(
        "serve", "Answer JSON requests, one per line on stdin (compile, check, play, omega, "
                 "table, test, export, agents, study, solve), one JSON answer per line, the "
                 "culture kept loaded");
    cmd->footer("The protocol: compiler/driver/SERVE.md");
    add_import_option(cmd, ctx);
    cmd->callback([&ctx] { ctx.exit_code = run_serve(ctx); });
}

} // namespace culture::driver
