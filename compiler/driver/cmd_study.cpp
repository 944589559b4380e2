// `culture study random|culture|tournament`: fairness studies into a results store (see
// runtime/study). Every option is checked before any work; a bad one is named (exit 2).

#include "commands.h"
#include "compile_support.h"
#include "culture/base/error.h"
#include "culture/dialogue/strategy.h"
#include "culture/study/runner.h"
#include "culture/study/study.h"
#include "strict_options.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <unistd.h>

namespace culture::driver {

// `culture` is linked without libmpi, whose loading would cost every process's start-up, and
// `culture-mpi` beside it with (compiler/driver/CMakeLists.txt): under mpirun, each rank of
// `culture study --mpi` becomes culture-mpi with the same arguments. Returns only on failure.
int exec_culture_mpi(const Context& ctx) {
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    const std::filesystem::path mpi = self.parent_path() / "culture-mpi";
    if (error || !std::filesystem::exists(mpi, error)) {
        throw base::UsageError(
            fmt::format("--mpi runs culture-mpi, which is not beside this culture ({}): it is "
                        "built where OpenMPI (libopenmpi-dev) is found",
                        self.parent_path().string()));
    }
    ctx.argv[0] = const_cast<char*>(mpi.c_str());
    ::execv(mpi.c_str(), ctx.argv);
    throw base::IoError(
        fmt::format("--mpi: cannot run {}: {}", mpi.string(), std::strerror(errno)));
}

namespace {

struct StudyCli {
    study::StudyOptions options;
    std::string convention = "authors";
};

int run_study_command(StudyCli& cli, const Context& ctx) {
    study::StudyOptions& o = cli.options;
    if (cli.convention == "paper") {
        o.convention = random::Convention::Paper;
    } else if (cli.convention != "authors") {
        throw base::UsageError(
            fmt::format("--convention '{}': give `paper` or `authors`", cli.convention));
    }
    if (o.mpi && o.shard != "1/1") {
        throw base::UsageError("--shard and --mpi: under MPI each rank takes its own shard; give "
                               "one or the other");
    }
    if (auto problem = study::validate(o)) {
        throw base::UsageError(*problem);
    }
    if (o.mpi && !study::mpi_linked()) {
        return exec_culture_mpi(ctx);
    }
    std::optional<model::Culture> culture;
    if (o.kind != study::Kind::Random) {
        culture = load_culture(o.culture_file, ctx);
        if (!culture) {
            return 1;
        }
        if (auto problem = study::check_culture(*culture, o.culture_file)) {
            throw base::InputError(*problem);
        }
    }
    return study::run_study(o, culture ? &*culture : nullptr);
}

void add_common(CLI::App* cmd, StudyCli& cli) {
    study::StudyOptions& o = cli.options;
    cmd->add_option("--out", o.out, "Output folder (results.sqlite is written there)")->required();
    add_integer(cmd, "--seed", o.seed,
                "Run seed: every culture, agent and dialogue seed derives from it (default 1)");
    // Each kind states its own default (set before this is called): random's is the paper's.
    add_integer(cmd, "--trials", o.trials,
                fmt::format("Trials (default {}{})", o.trials,
                            o.kind == study::Kind::Random ? ", as the paper ran" : ""));
    add_integer(cmd, "--agents", o.agents, "Agents per trial (default 50)");
    add_list(cmd, "--strategies", o.strategies,
             "Strategies, comma-separated (default: random,min_cost,offensive,defensive)");
    add_integer(cmd, "--threads", o.threads,
                fmt::format("Threads (default: all cores; never more than the agents; at most {})",
                            study::kMaxThreads),
                0U, study::kMaxThreads);
    cmd->add_option("--shard", o.shard,
                    "Compute shard k of N of the trials (k/N; merge the "
                    "stores with `culture merge`)");
    cmd->add_flag("--resume", o.resume, "Continue the store in --out (same parameters)");
    cmd->add_flag("--quiet", o.quiet, "No progress bar");
    cmd->add_flag("--mpi", o.mpi, "Run under mpirun: rank r takes shard r+1 of N, rank 0 writes");
}

void add_budgets(CLI::App* cmd, StudyCli& cli) {
    study::StudyOptions& o = cli.options;
    cmd->add_option("--budgets", o.budgets, "Budgets LO..HI, or one budget N (default 0..59)");
    cmd->add_option("--y1", o.y1, "DAG dissimilarity weight of one-sided arcs (default 2/3)");
    cmd->add_option("--y2", o.y2, "DAG dissimilarity weight of pairs with no arc (default 1/3)");
}

} // namespace

void register_study(CLI::App& app, Context& ctx) {
    CLI::App* study = app.add_subcommand(
        "study", "Fairness studies: random cultures (the paper's section 5), a culture's audit, "
                 "strategy tournaments");
    study->require_subcommand(1);

    auto random_cli = std::make_shared<StudyCli>();
    random_cli->options.kind = study::Kind::Random;
    random_cli->options.trials = 1900;
    CLI::App* random = study->add_subcommand(
        "random",
        "The paper's randomised experiment: a random culture and random agents per trial");
    add_common(random, *random_cli);
    add_budgets(random, *random_cli);
    random->add_flag("--unrestricted", random_cli->options.unrestricted,
                     "Only unlimited-budget dialogues (the privacy-cost ECDF)");
    random->add_option("--convention", random_cli->convention,
                       "Random cultures as the `authors`' code made them (default) or as the "
                       "`paper` describes them");
    add_integer(random, "--arguments", random_cli->options.arguments,
                "Arguments per culture, the motion included (default 50)");
    add_integer(random, "--attacks", random_cli->options.attacks,
                "Attack samples (authors) or distinct attacks (paper) (default 400)");
    random->callback([random_cli, &ctx] { ctx.exit_code = run_study_command(*random_cli, ctx); });

    auto culture_cli = std::make_shared<StudyCli>();
    culture_cli->options.kind = study::Kind::Culture;
    CLI::App* culture = study->add_subcommand(
        "culture", "Audit a culture: agents from its population, losses per budget, which costs "
                   "make it unfair");
    culture->add_option("file", culture_cli->options.culture_file, "The culture (.culture/.cbin)")
        ->required();
    add_common(culture, *culture_cli);
    add_budgets(culture, *culture_cli);
    add_import_option(culture, ctx);
    culture->callback(
        [culture_cli, &ctx] { ctx.exit_code = run_study_command(*culture_cli, ctx); });

    auto tour_cli = std::make_shared<StudyCli>();
    tour_cli->options.kind = study::Kind::Tournament;
    CLI::App* tour = study->add_subcommand(
        "tournament", "Every strategy as proponent against every strategy as opponent");
    tour->add_option("file", tour_cli->options.culture_file, "The culture (.culture/.cbin)")
        ->required();
    add_common(tour, *tour_cli);
    tour->add_option("--budget", tour_cli->options.budget,
                     "Both players' budget: an integer or `unlimited` (default 10)");
    tour->add_option("--budget-pro", tour_cli->options.budget_pro, "The proponent's budget");
    tour->add_option("--budget-opp", tour_cli->options.budget_opp, "The opponent's budget");
    add_import_option(tour, ctx);
    tour->callback([tour_cli, &ctx] { ctx.exit_code = run_study_command(*tour_cli, ctx); });
}

} // namespace culture::driver
