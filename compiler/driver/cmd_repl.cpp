// `culture repl FILE`: explore a culture by hand (see runtime/repl). Under a terminal it edits
// lines with history and Tab completion; with standard input redirected it reads commands line
// by line and prints only their answers (`--echo` also prints each command after "> "), and
// exits 1 if any command failed.

#include "commands.h"
#include "compile_support.h"
#include "culture/agents/agent_spec.h"
#include "culture/io/file.h"
#include "culture/repl/run.h"
#include "culture/repl/session.h"

#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace culture::driver {

namespace {

struct ReplOptions {
    std::string file;
    std::string script;
    std::string agents_file;
    bool echo = false;
};

int run_repl(const ReplOptions& opt, const Context& ctx) {
    std::optional<model::Culture> culture = load_culture(opt.file, ctx);
    if (!culture) {
        return 1;
    }
    repl::Session session(std::move(*culture));
    if (!opt.agents_file.empty()) {
        // The same as typing `load FILE` first; a bad file is a usage error.
        std::ostringstream loaded;
        session.execute(fmt::format("load \"{}\"", opt.agents_file), loaded);
        if (session.error_count() != 0) {
            fmt::print(stderr, "culture repl: --agents: {}", loaded.str().substr(7));
            return 2;
        }
    }
    repl::RunOptions run;
    run.echo = opt.echo;
    if (!opt.script.empty()) {
        auto text = io::read_file(opt.script);
        if (auto* error = std::get_if<io::Error>(&text)) {
            fmt::print(stderr, "culture repl: error: --script {}\n", error->message);
            return 2;
        }
        std::istringstream in(std::move(std::get<std::string>(text)));
        return repl::run_script(session, in, std::cout, run);
    }
    return repl::run(session, run);
}

} // namespace

void register_repl(CLI::App& app, Context& ctx) {
    auto opt = std::make_shared<ReplOptions>();
    CLI::App* cmd = app.add_subcommand("repl", "Explore a culture interactively (type `help`)");
    cmd->add_option("file", opt->file, "The culture (.culture or .cbin)")->required();
    add_import_option(cmd, ctx);
    cmd->add_option("--agents", opt->agents_file,
                    "JSON file of agent descriptions to load first (as the `load` command)");
    cmd->add_option("--script", opt->script, "Run the commands of a file instead of stdin");
    cmd->add_flag("--echo", opt->echo,
                  "When not interactive, print each command after \"> \" before its answer");
    cmd->callback([opt, &ctx] { ctx.exit_code = run_repl(*opt, ctx); });
}

} // namespace culture::driver
