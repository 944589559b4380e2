// The results-store subcommands shared by every study kind:
//   culture export-results DIR --csv out.csv [--table T]   a table of the store as CSV
//   culture export-results DIR --digest                    the store's content digest
//   culture merge OUT IN...                                combine stores of one study (shards)
//   culture report DIR [--out FOLDER]                      figures + summary, by study kind
// Errors name the store and what is wrong; exit 1 for a bad or missing store, 2 for usage.

#include "commands.h"
#include "culture/io/file.h"
#include "culture/results/export.h"
#include "culture/results/store.h"
#include "report_kinds.h"

#include <fmt/format.h>
#include <memory>

namespace culture::driver {

namespace fs = std::filesystem;

namespace {

struct ExportOptions {
    std::string dir, csv, table;
    bool digest = false;
};

int run_export(const ExportOptions& opt) {
    try {
        const results::Store store = results::Store::open(opt.dir);
        if (opt.digest) {
            fmt::print("{:016x}\n", store.content_digest());
        }
        if (!opt.csv.empty()) {
            if (io::same_file(opt.csv, store.path())) {
                fmt::print(stderr,
                           "culture export-results: error: --csv {} is the results store "
                           "itself; give another file\n",
                           opt.csv);
                return 2;
            }
            const std::string table =
                opt.table.empty() ? store.info().tables.at(0).name : opt.table;
            results::export_csv(store, table, opt.csv);
            fmt::print(stderr, "wrote table {} of {} to {}\n", table, opt.dir, opt.csv);
        }
        if (!opt.digest && opt.csv.empty()) {
            fmt::print(stderr, "culture export-results: error: give --csv FILE or --digest\n");
            return 2;
        }
        return 0;
    } catch (const results::StoreError& e) {
        fmt::print(stderr, "culture export-results: error: {}\n", e.what());
        return 1;
    }
}

struct MergeOptions {
    std::string out;
    std::vector<std::string> inputs;
};

int run_merge(const MergeOptions& opt) {
    try {
        const results::Store first = results::Store::open(opt.inputs.at(0));
        results::RunInfo info = first.info();
        for (results::Param& p : info.params) {
            if (p.may_differ_in_merge) {
                p.value = "merged";
            }
        }
        results::Store out = results::Store::resume(opt.out, info);
        std::size_t units = 0;
        for (const std::string& in : opt.inputs) {
            units += out.merge_from(in);
        }
        fmt::print(stderr, "merged {} units into {} ({} in all)\n", units, opt.out,
                   out.done_units().size());
        return 0;
    } catch (const results::StoreError& e) {
        fmt::print(stderr, "culture merge: error: {}\n", e.what());
        return 1;
    }
}

struct ReportOptions {
    std::string dir, out;
};

int run_report(const ReportOptions& opt) {
    try {
        const results::Store store = results::Store::open(opt.dir);
        const fs::path out = opt.out.empty() ? fs::path(opt.dir) / "report" : fs::path(opt.out);
        const ReportKind* kind = find_report_kind(store.info().kind);
        if (kind == nullptr) {
            fmt::print(stderr,
                       "culture report: error: {} holds a `{}` study, which has no report "
                       "(known kinds: {})\n",
                       opt.dir, store.info().kind, report_kind_names());
            return 1;
        }
        std::error_code ec;
        fs::create_directories(out / "data", ec);
        if (ec) {
            fmt::print(stderr, "culture report: error: {}: cannot create the folder: {}\n",
                       out.string(), ec.message());
            return 1;
        }
        kind->render(store, out);
        fmt::print(stderr, "report of the `{}` study in {}: {}\n", store.info().kind, opt.dir,
                   (out / "summary.md").string());
        return 0;
    } catch (const results::StoreError& e) {
        fmt::print(stderr, "culture report: error: {}\n", e.what());
        return 1;
    }
}

} // namespace

void register_export_results(CLI::App& app, Context& ctx) {
    auto opt = std::make_shared<ExportOptions>();
    CLI::App* cmd =
        app.add_subcommand("export-results", "Export a table of a study's results store as CSV");
    cmd->add_option("dir", opt->dir, "The study's output folder (or its results.sqlite)")
        ->required();
    cmd->add_option("--csv", opt->csv, "Write the table to this CSV file");
    cmd->add_option("--table", opt->table, "The table (default: the study's main table)");
    cmd->add_flag("--digest", opt->digest,
                  "Print the content digest (equal for runs that computed the same results)");
    cmd->callback([opt, &ctx] { ctx.exit_code = run_export(*opt); });
}

void register_merge(CLI::App& app, Context& ctx) {
    auto opt = std::make_shared<MergeOptions>();
    CLI::App* cmd = app.add_subcommand(
        "merge", "Merge results stores of one study (e.g. its --shard runs) into one");
    cmd->add_option("out", opt->out, "The output folder (created, or extended)")->required();
    cmd->add_option("inputs", opt->inputs, "Study output folders to merge")->required();
    cmd->callback([opt, &ctx] { ctx.exit_code = run_merge(*opt); });
}

void register_report(CLI::App& app, Context& ctx) {
    auto opt = std::make_shared<ReportOptions>();
    CLI::App* cmd = app.add_subcommand(
        "report", "Figures (PNG + SVG) and a markdown summary of a study's results");
    cmd->add_option("dir", opt->dir, "The study's output folder")->required();
    cmd->add_option("--out", opt->out, "Where to write the report (default DIR/report)");
    cmd->callback([opt, &ctx] { ctx.exit_code = run_report(*opt); });
}

} // namespace culture::driver
