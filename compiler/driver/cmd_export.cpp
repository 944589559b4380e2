// culture export --format i23|apx|dot|json FILE -o out: the expanded framework for other tools.
#include "commands.h"
#include "compile_support.h"
#include "culture/export/export.h"

#include <cstdio>
#include <fmt/format.h>
#include <fstream>

namespace culture::driver {

void register_export(CLI::App& app, Context& ctx) {
    auto* cmd = app.add_subcommand("export", "Write the expanded framework (canonical order) as "
                                             "ICCMA i23, apx, Graphviz dot or JSON");
    auto file = std::make_shared<std::string>();
    auto format = std::make_shared<std::string>("i23");
    auto output = std::make_shared<std::string>();
    cmd->add_option("file", *file, "The .culture (or .cbin) file")->required();
    cmd->add_option("-f,--format", *format,
                    "i23 (ICCMA 2023, 1-based ids), apx (named), dot, "
                    "json (names, ids, costs, sentences, verifiers)")
        ->check(CLI::IsMember({"i23", "apx", "dot", "json"}))
        ->capture_default_str();
    cmd->add_option("-o,--output", *output, "Output file (default: standard output)");
    add_import_option(cmd, ctx);
    cmd->callback([&ctx, file, format, output] {
        std::optional<model::Culture> culture = load_culture(*file, ctx);
        if (!culture) {
            ctx.exit_code = 1;
            return;
        }
        const std::string text = exporter::write(*culture, *exporter::parse_format(*format));
        if (output->empty() || *output == "-") {
            fmt::print("{}", text);
        } else {
            std::ofstream out(*output, std::ios::binary);
            out << text;
            if (!out) {
                fmt::print(stderr, "culture export: error: cannot write `{}`\n", *output);
                ctx.exit_code = 2;
                return;
            }
        }
        ctx.exit_code = 0;
    });
}

} // namespace culture::driver
