// `culture solve`: the argumentation engine behind the ICCMA 2023 solver interface, so that
// standard harnesses (probo2) can run it:
//   culture solve                      author and version
//   culture solve --problems           [DC-CO,DS-CO,...]
//   culture solve --formats            [i23,apx,tgf]
//   culture solve -p DS-PR -f file.i23 -a 3 [-fo i23|apx|tgf] [--check]
// Answers are printed as the 2023 competition does: YES / NO, a witness line "w 1 2 5" after a
// DC YES or a DS NO, "w ..." or NO for SE, one "w ..." line per extension for EE.

#include "commands.h"
#include "culture/argu/check.h"
#include "culture/argu/read.h"
#include "culture/argu/solve.h"
#include "culture/version.h"

#include <fmt/format.h>
#include <string>

namespace culture::driver {

namespace {

struct SolveOptions {
    std::string problem;
    std::string file;
    std::string argument;
    std::string format;
    bool problems = false;
    bool formats = false;
    bool check = false;
};

std::string witness_line(const argu::ReadResult& read, const argu::Extension& e) {
    std::string line = "w";
    for (argu::NodeId x : e) {
        line += ' ';
        line += argu::argument_name(read, x);
    }
    return line;
}

// --check: verifies an answer's witness against the definitions, independently of the search.
bool witness_holds(const argu::Framework& af, argu::Semantics semantics, const argu::Extension& e) {
    return argu::is_extension(af, semantics, argu::to_bitset(af, e));
}

int run_solve(const SolveOptions& opt) {
    if (opt.problems) {
        std::string list;
        for (argu::Task t : argu::supported_tasks()) {
            list += (list.empty() ? "" : ",") + argu::task_name(t);
        }
        fmt::print("[{}]\n", list);
        return 0;
    }
    if (opt.formats) {
        fmt::print("[i23,apx,tgf]\n");
        return 0;
    }
    if (opt.problem.empty() && opt.file.empty()) {
        fmt::print("culture {}\nThe culture project (argumentation engine: grounded "
                   "propagation, directional restriction, CEGAR over CaDiCaL)\n",
                   culture::kVersion);
        return 0;
    }
    const std::optional<argu::Task> task = argu::parse_task(opt.problem);
    if (!task) {
        fmt::print(stderr, "culture solve: unknown problem \"{}\" (see --problems)\n", opt.problem);
        return 2;
    }
    if (opt.file.empty()) {
        fmt::print(stderr, "culture solve: -f FILE is required\n");
        return 2;
    }
    std::optional<argu::Format> format;
    if (!opt.format.empty()) {
        format = argu::parse_format(opt.format);
        if (!format) {
            fmt::print(stderr, "culture solve: unknown format \"{}\" (see --formats)\n",
                       opt.format);
            return 2;
        }
    } else {
        // ICCMA 2023 instances come as .af / .i23; apx and tgf are recognised by extension.
        format = argu::format_of(opt.file).value_or(argu::Format::I23);
    }
    if (task->needs_argument() && opt.argument.empty()) {
        fmt::print(stderr, "culture solve: {} needs an argument (-a)\n", opt.problem);
        return 2;
    }
    const argu::ReadResult read = argu::read_framework(opt.file, *format);
    if (read.error) {
        fmt::print(stderr, "{}\n", read.error->to_string());
        return 1;
    }
    const argu::Framework& af = read.framework;
    bool checked = true;
    auto verify = [&](const argu::Extension& e, std::optional<argu::NodeId> must_have,
                      std::optional<argu::NodeId> must_lack) {
        if (!opt.check) {
            return;
        }
        const base::Bitset set = argu::to_bitset(af, e);
        const bool ok = witness_holds(af, task->semantics, e) &&
                        (!must_have || set.test(*must_have)) &&
                        (!must_lack || !set.test(*must_lack));
        if (!ok) {
            fmt::print(stderr, "culture solve: check failed: {} is not a valid witness\n",
                       witness_line(read, e));
            checked = false;
        }
    };

    if (task->needs_argument()) {
        const std::optional<argu::NodeId> query = argu::find_argument(read, opt.argument);
        if (!query) {
            fmt::print(stderr, "{}: error: no argument \"{}\" in the framework\n", opt.file,
                       opt.argument);
            return 2;
        }
        const argu::Decision d = argu::decide(af, *task, *query);
        fmt::print("{}\n", d.accepted ? "YES" : "NO");
        if (d.witness) {
            fmt::print("{}\n", witness_line(read, *d.witness));
            const bool credulous = task->mode == argu::Mode::Credulous;
            verify(*d.witness, credulous ? query : std::nullopt, credulous ? std::nullopt : query);
        }
    } else if (task->mode == argu::Mode::SomeExtension) {
        const std::optional<argu::Extension> e = argu::some_extension(af, task->semantics);
        fmt::print("{}\n", e ? witness_line(read, *e) : "NO");
        if (e) {
            verify(*e, std::nullopt, std::nullopt);
        }
    } else {
        argu::each_extension(af, task->semantics, [&](const argu::Extension& e) {
            fmt::print("{}\n", witness_line(read, e));
            verify(e, std::nullopt, std::nullopt);
            return true;
        });
    }
    std::fflush(stdout);
    if (opt.check && checked) {
        fmt::print(stderr, "c check: witness verified\n");
    }
    return checked ? 0 : 3;
}

} // namespace

void register_solve(CLI::App& app, Context& ctx) {
    auto opt = std::make_shared<SolveOptions>();
    CLI::App* cmd = app.add_subcommand(
        "solve", "Answer an ICCMA argumentation task on a framework file (ICCMA 2023 interface)");
    cmd->add_option("-p,--problem", opt->problem, "Task, e.g. DS-PR (see --problems)");
    cmd->add_option("-f,--file", opt->file, "Framework file");
    cmd->add_option("-a,--argument", opt->argument, "Query argument (DC-* and DS-* tasks)");
    cmd->add_option("--fo,--format", opt->format,
                    "File format: i23, apx or tgf (default: by extension, else i23); "
                    "the ICCMA spelling -fo is accepted");
    cmd->add_flag("--problems", opt->problems, "List the supported tasks");
    cmd->add_flag("--formats", opt->formats, "List the supported file formats");
    cmd->add_flag("--check", opt->check,
                  "Verify every witness against the definitions (exit 3 if one fails)");
    cmd->callback([opt, &ctx] { ctx.exit_code = run_solve(*opt); });
}

} // namespace culture::driver
