#pragma once
// Shared by the compiler's subcommands (check, build, dump, export): options from the driver
// context and diagnostics printing (colour when stderr is a terminal).

#include "commands.h"
#include "culture/compiler/compile.h"

namespace culture::driver {

compiler::CompileOptions compile_options(const Context& ctx);
void print_diagnostics(const compiler::CompileOutput& out);
// `-I DIR` after the subcommand name too (`culture check -I lib f.culture`), into ctx.
void add_import_option(CLI::App* cmd, Context& ctx);

} // namespace culture::driver
