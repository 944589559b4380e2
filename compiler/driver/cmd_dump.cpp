// culture dump --ast|--ir|--af|--bytecode FILE: the compiler's stages as text.
#include "commands.h"
#include "compile_support.h"
#include "culture/export/export.h"
#include "culture/model/disassemble.h"
#include "culture/model/serialize.h"

#include <fmt/format.h>

namespace culture::driver {

namespace {

struct DumpArgs {
    std::string file;
    bool ast = false, ir = false, af = false, bytecode = false;
};

} // namespace

void register_dump(CLI::App& app, Context& ctx) {
    auto* cmd = app.add_subcommand("dump", "Print a compiler stage as text: the AST, the culture "
                                           "IR, the expanded framework or the verifier bytecode");
    auto args = std::make_shared<DumpArgs>();
    auto* group = cmd->add_option_group("stage", "What to print (exactly one)");
    group->add_flag("--ast", args->ast, "The syntax tree, as parsed (printed even with errors)");
    group->add_flag("--ir", args->ir, "The checked culture IR: features, arguments, attacks");
    group->add_flag("--af", args->af, "The alteroceptive expansion in canonical order");
    group->add_flag("--bytecode", args->bytecode, "The verifier bytecode, disassembled");
    group->require_option(1);
    cmd->add_option("file", args->file, "The .culture file (or a .cbin for --af/--bytecode)")
        ->required();
    add_import_option(cmd, ctx);
    cmd->callback([&ctx, args] {
        if (args->af || args->bytecode) {
            std::optional<model::Culture> culture = load_culture(args->file, ctx);
            if (!culture) {
                ctx.exit_code = 1;
                return;
            }
            fmt::print("{}",
                       args->af ? exporter::write_af(*culture) : model::disassemble_all(*culture));
            ctx.exit_code = 0;
            return;
        }
        if (model::looks_compiled(args->file)) {
            // A .cbin keeps no AST or IR: only the stages after codegen can be shown.
            fmt::print(stderr,
                       "culture dump: error: {} is a compiled culture (.cbin); --{} needs the "
                       ".culture source (--af and --bytecode read a .cbin)\n",
                       args->file, args->ast ? "ast" : "ir");
            ctx.exit_code = 1;
            return;
        }
        compiler::CompileOptions options = compile_options(ctx);
        options.dump_ast = args->ast;
        options.dump_ir = args->ir;
        const compiler::CompileOutput out = compiler::compile_file(args->file, options);
        print_diagnostics(out);
        fmt::print("{}", args->ast ? out.ast_dump : out.ir_dump);
        ctx.exit_code = out.ok() ? 0 : 1;
    });
}

} // namespace culture::driver
