// The `culture` driver: one binary, one subcommand per tool.

#include "commands.h"
#include "compile_support.h"
#include "culture/version.h"

#include <cstdio>
#include <exception>
#include <fmt/format.h>
#include <string>
#include <string_view>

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
    culture::driver::add_import_option(&app, ctx);
#define CULTURE_COMMAND(name) culture::driver::register_##name(app, ctx);
#include "command_list.def"
#undef CULTURE_COMMAND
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
        const int status = app.exit(e);
        return status == 0 ? 0 : 2;
    } catch (const std::exception& e) {
        fmt::print(stderr, "culture: internal error: {}\n", e.what());
        return 3;
    }
    return ctx.exit_code;
}
