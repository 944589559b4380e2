#pragma once
// Every subcommand of the `culture` driver registers itself through one function here. A
// subcommand's callback stores its exit status in Context::exit_code, or throws base::Error,
// which main() prints and maps: the one contract is culture/base/error.h (0 success, 1 the input
// is wrong, 2 bad usage or an I/O failure, every "cannot write" included, 3 internal error).

#include "culture/model/culture.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace culture::driver {

struct Context {
    int exit_code = 0;
    std::vector<std::string> import_paths; // -I, shared by every subcommand that compiles
    char** argv = nullptr; // the command line, for `study --mpi` to exec culture-mpi
};

// Compiles a .culture file or loads a .cbin file (by its magic, not its name). Prints
// diagnostics to stderr; nullopt when there were errors. verifier_sources, when given, receives
// the source text of each chunk's verifier if the culture was compiled (a .cbin has none).
// With warnings false, only errors are printed (`play --quiet`: `culture check` reports them).
std::optional<model::Culture> load_culture(const std::filesystem::path& path, const Context& ctx,
                                           std::vector<std::string>* verifier_sources = nullptr,
                                           bool warnings = true);

// `culture` is linked without libmpi and `culture-mpi` with it (compiler/driver/CMakeLists.txt):
// `study --mpi` and `sim --trials --mpi` exec culture-mpi with the same arguments. Returns only
// by throwing base::Error (cmd_study.cpp).
int exec_culture_mpi(const Context& ctx);

void register_check(CLI::App& app, Context& ctx);          // culture check
void register_test(CLI::App& app, Context& ctx);           // culture test (expectations)
void register_table(CLI::App& app, Context& ctx);          // culture table (omega of pairs)
void register_build(CLI::App& app, Context& ctx);          // culture build
void register_dump(CLI::App& app, Context& ctx);           // culture dump
void register_export(CLI::App& app, Context& ctx);         // culture export
void register_solve(CLI::App& app, Context& ctx);          // culture solve (ICCMA interface)
void register_play(CLI::App& app, Context& ctx);           // culture play
void register_repl(CLI::App& app, Context& ctx);           // culture repl
void register_export_results(CLI::App& app, Context& ctx); // culture export-results
void register_merge(CLI::App& app, Context& ctx);          // culture merge
void register_report(CLI::App& app, Context& ctx);         // culture report
void register_sim(CLI::App& app, Context& ctx);            // culture sim (the boat simulator)
void register_study(CLI::App& app, Context& ctx);          // culture study
void register_lsp(CLI::App& app, Context& ctx);            // culture lsp (editors)
void register_completion(CLI::App& app, Context& ctx);     // culture completion (bash, man)
void register_serve(CLI::App& app, Context& ctx);          // culture serve (JSON lines)

} // namespace culture::driver
