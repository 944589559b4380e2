// The `culture` driver: one binary, one subcommand per tool.

#include "commands.h"
#include "compile_support.h"
#include "culture/base/error.h"
#include "culture/base/suggest.h"
#include "culture/base/text.h"
#include "culture/version.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fmt/format.h>
#include <iostream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace {

// Every option that takes a value refuses an empty one, in every subcommand: an empty value
// used to fall back silently to the default (`-o ''` overwrote FILE.cbin, `--budget ''` meant
// the culture's budget).
void refuse_empty_values(CLI::App& app) {
    const CLI::Validator non_empty(
        [](std::string& value) {
            return value.empty() ? std::string("the value is empty") : std::string();
        },
        "");
    for (CLI::Option* option : app.get_options()) {
        if (option->get_type_size() != 0) {
            option->check(non_empty);
        }
    }
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
        refuse_empty_values(*sub);
    }
}

// `culture bogus` should say that bogus is not a command, not that a command is required.
bool names_unknown_command(CLI::App& app, int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg(argv[i]);
        if (arg == "-I" || arg == "--import-path") {
            ++i; // its value
            continue;
        }
        if (arg.empty() || arg[0] == '-') {
            continue;
        }
        if (app.get_subcommands([&](CLI::App* sub) { return sub->check_name(std::string(arg)); })
                .empty()) {
            std::string commands;
            std::vector<std::string> names;
            for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
                commands += (commands.empty() ? "" : ", ") + sub->get_name();
                names.push_back(sub->get_name());
            }
            fmt::print(stderr, "culture: error: unknown command '{}' (commands: {}){}\n", arg,
                       commands, culture::base::did_you_mean(arg, names));
            return true;
        }
        return false;
    }
    return false;
}

// The subcommand that was parsing, deepest first ("culture study random"), for messages.
CLI::App* parsing_subcommand(CLI::App& app, std::string& path) {
    CLI::App* sub = &app;
    path = "culture";
    while (!sub->get_subcommands().empty()) {
        sub = sub->get_subcommands().front();
        path += " " + sub->get_name();
    }
    return sub;
}

// `culture play ... --budgett 3` should name the option and suggest the right one; CLI11 says
// only "The following arguments were not expected: 3 --budgett". True when it said so.
bool names_unknown_option(CLI::App& app, const CLI::ParseError& error) {
    if (dynamic_cast<const CLI::ExtrasError*>(&error) == nullptr) {
        return false;
    }
    std::string path;
    CLI::App* sub = parsing_subcommand(app, path);
    std::vector<std::string> names;
    for (CLI::App* level = sub; level != nullptr; level = level->get_parent()) {
        for (const CLI::Option* option : level->get_options()) {
            for (const std::string& name : option->get_lnames()) {
                names.push_back("--" + name);
            }
        }
    }
    for (const std::string& arg : sub->remaining()) {
        if (arg.size() > 2 && arg.starts_with("--")) {
            const std::string name = arg.substr(0, arg.find('='));
            fmt::print(stderr,
                       "{}: error: unknown option '{}'{}\nRun with --help for more "
                       "information.\n",
                       path, culture::base::printable(name),
                       culture::base::did_you_mean(name, names));
            return true;
        }
    }
    return false;
}

// Output that did not reach its destination is a failure, whichever command wrote it.
bool standard_output_failed() {
    std::cout.flush();
    return std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || !std::cout;
}

} // namespace

namespace base = culture::base;

int main(int argc, char** argv) {
    // CLI11 answers --version by throwing, and the first exception of a fully static binary
    // sorts every unwind table entry (about 10 ms, see compiler/driver/CMakeLists.txt); version
    // probes of harnesses should cost what a query's start-up costs.
    if (argc == 2 && std::string_view(argv[1]) == "--version") {
        fmt::print("culture {}\n", culture::kVersion);
        return 0;
    }
    CLI::App app{"culture: a language, compiler and runtime for privacy-aware, rule-aware "
                 "conflict resolution between agents"};
    app.set_version_flag("--version", std::string("culture ") + culture::kVersion);
    app.require_subcommand(1);
    culture::driver::Context ctx;
    ctx.argv = argv;
    culture::driver::add_import_option(&app, ctx);
#define CULTURE_COMMAND(name) culture::driver::register_##name(app, ctx);
#include "command_list.def"
#undef CULTURE_COMMAND
    refuse_empty_values(app);
    if (names_unknown_command(app, argc, argv)) {
        return 2;
    }
    // ICCMA harnesses spell the format option of `culture solve` "-fo"; CLI11 allows only
    // one-letter names after a single dash, so it is read as "--fo".
    for (int i = 1; i < argc; ++i) {
        if (std::string_view(argv[i]) == "-fo") {
            argv[i] = const_cast<char*>("--fo");
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (names_unknown_option(app, e)) {
            return 2;
        }
        if (e.get_exit_code() == 0) {
            return app.exit(e); // --help, --version
        }
        // CLI11's own messages ("--format: xml not in {...}"), in the form of every other error:
        // "culture export: error: ...".
        std::string path;
        parsing_subcommand(app, path);
        fmt::print(stderr, "{}: error: {}\nRun with --help for more information.\n", path,
                   base::printable(e.what()));
        return 2;
    } catch (const base::Error& e) {
        // The one error contract (culture/base/error.h): the fault decides the exit status.
        const std::vector<CLI::App*> ran = app.get_subcommands();
        fmt::print(stderr, "culture{}{}: error: {}\n", ran.empty() ? "" : " ",
                   ran.empty() ? "" : ran.front()->get_name(), base::printable(e.what()));
        return e.exit_status();
    } catch (const std::system_error& e) {
        // fmt::print throws this when a write to standard output fails.
        fmt::print(stderr, "culture: error: cannot write: {}\n", base::printable(e.what()));
        return base::exit_status(base::Fault::Io);
    } catch (const std::exception& e) {
        fmt::print(stderr, "culture: internal error: {}\n", base::printable(e.what()));
        return base::exit_status(base::Fault::Internal);
    }
    if (standard_output_failed()) {
        fmt::print(stderr, "culture: error: cannot write standard output: {}\n",
                   std::strerror(errno != 0 ? errno : EIO));
        return ctx.exit_code != 0 ? ctx.exit_code : 2;
    }
    return ctx.exit_code;
}
