// The results-store subcommands shared by every study kind:
//   culture export-results DIR --csv out.csv [--table T]   a table of the store as CSV
//   culture export-results DIR --digest                    the store's content digest
//   culture merge OUT IN...                                combine stores of one study (shards)
//   culture report DIR [--out FOLDER]                      figures + summary, by study kind
// Errors name the store and what is wrong; exit 1 for a bad or missing store, 2 for usage or a
// file that cannot be written (the one contract: culture/base/error.h).

#include "commands.h"
#include "culture/base/suggest.h"
#include "culture/base/text.h"
#include "culture/io/file.h"
#include "culture/results/export.h"
#include "culture/results/store.h"
#include "culture/sim/report_kinds.h"
#include "culture/study/options.h"
#include "report_kinds.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fmt/format.h>
#include <memory>
#include <optional>
#include <unistd.h>

namespace culture::driver {

namespace fs = std::filesystem;

namespace {

// The files SQLite keeps beside a store: an output written over one of them loses the store's
// committed units.
bool is_store_file(const fs::path& out, const fs::path& store) {
    std::error_code ec;
    const fs::path target = fs::weakly_canonical(fs::absolute(out), ec);
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
        const fs::path file(store.string() + suffix);
        if (io::same_file(out, file) ||
            (!ec && target == fs::weakly_canonical(fs::absolute(file), ec))) {
            return true;
        }
    }
    return false;
}

struct ExportOptions {
    std::string dir, csv, table;
    bool digest = false;
};

int run_export(const ExportOptions& opt) {
    try {
        if (!opt.digest && opt.csv.empty()) {
            fmt::print(stderr, "culture export-results: error: give --csv FILE or --digest\n");
            return 2;
        }
        const results::Store store = results::Store::open(opt.dir);
        if (opt.digest) {
            fmt::print("{:016x}\n", store.content_digest());
        }
        if (!opt.csv.empty()) {
            if (opt.csv != "-" && is_store_file(opt.csv, store.path())) {
                fmt::print(stderr,
                           "culture export-results: error: --csv {} is the results store or one "
                           "of its journal files; give another file\n",
                           base::printable(opt.csv));
                return 2;
            }
            const std::string table =
                opt.table.empty() ? store.info().tables.at(0).name : opt.table;
            if (store.info().table(table) == nullptr) {
                // A name on the command line, not a fault of the store: a usage error.
                std::vector<std::string> names;
                std::string list;
                for (const auto& t : store.info().tables) {
                    names.push_back(t.name);
                    list += (list.empty() ? "" : ", ") + t.name;
                }
                fmt::print(stderr,
                           "culture export-results: error: --table {}: the {} study's store has "
                           "no such table (tables: {}){}\n",
                           base::printable(table), base::printable(store.info().kind), list,
                           base::did_you_mean(table, names));
                return 2;
            }
            results::export_csv(store, table, opt.csv);
            if (opt.csv != "-") {
                fmt::print(stderr, "wrote table {} of {} to {}\n", table, base::printable(opt.dir),
                           base::printable(opt.csv));
            }
        }
        return 0;
    } catch (const results::StoreError& e) {
        fmt::print(stderr, "culture export-results: error: {}\n", base::printable(e.what()));
        return e.exit_status(); // 1 a bad store, 2 one that cannot be written
    }
}

struct MergeOptions {
    std::string out;
    std::vector<std::string> inputs;
};

// Every input is opened and checked against the first before anything is written; the units
// are then written in one transaction, so a failed merge leaves the output as it was (or no
// output store at all).
int run_merge(const MergeOptions& opt) {
    const fs::path out_store = fs::path(opt.out) / results::kStoreFile;
    std::error_code ec;
    const bool existed = fs::exists(out_store, ec);
    const bool folder_existed = fs::exists(opt.out, ec);
    try {
        std::vector<results::Store> inputs;
        for (const std::string& in : opt.inputs) {
            inputs.push_back(results::Store::open(in));
            if (fs::exists(out_store, ec) && io::same_file(inputs.back().path(), out_store)) {
                fmt::print(stderr, "culture merge: error: {} is the output store itself\n",
                           base::printable(in));
                return 2;
            }
        }
        for (std::size_t i = 1; i < inputs.size(); ++i) {
            inputs[0].check_mergeable(inputs[i]);
        }
        results::RunInfo info = inputs[0].info();
        for (results::Param& p : info.params) {
            if (p.may_differ_in_merge) {
                p.value = "merged";
            }
        }
        try {
            results::Store out = results::Store::resume(opt.out, info);
            std::size_t units = 0;
            for (const results::Store& in : inputs) {
                units += out.merge_from(in);
            }
            out.commit();
            fmt::print(stderr, "merged {} units into {} ({} in all)\n", units,
                       base::printable(opt.out), out.done_units().size());
        } catch (...) {
            if (!existed) { // no partial output store
                for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
                    fs::remove(fs::path(out_store.string() + suffix), ec);
                }
                if (!folder_existed) {
                    fs::remove(opt.out, ec);
                }
            }
            throw;
        }
        return 0;
    } catch (const results::StoreError& e) {
        fmt::print(stderr, "culture merge: error: {}\n", base::printable(e.what()));
        return e.exit_status(); // 1 a bad store, 2 one that cannot be written
    }
}

// Why `out` cannot receive a report of the store at `store`, if it cannot: it holds the store
// (a study folder), or it is something else than a previous report.
std::optional<std::string> check_report_folder(const fs::path& out, const fs::path& store) {
    std::error_code ec;
    const fs::path folder = fs::weakly_canonical(out, ec);
    const fs::path file = fs::weakly_canonical(fs::absolute(store), ec);
    const auto [end, unused] =
        std::mismatch(folder.begin(), folder.end(), file.begin(), file.end());
    if (end == folder.end()) {
        return fmt::format("--out {} holds the results store {}: give a folder of its own",
                           out.string(), store.string());
    }
    if (!fs::exists(out, ec)) {
        return std::nullopt;
    }
    if (!fs::is_directory(out, ec)) {
        return fmt::format("--out {} is a file, not a report folder", out.string());
    }
    if (!fs::exists(out / "summary.md", ec) && !fs::is_empty(out, ec)) {
        return fmt::format("--out {} exists and is not a report (no summary.md): give a new "
                           "folder, or remove it",
                           out.string());
    }
    return std::nullopt;
}

// Puts the complete folder `built` in the place of `out`: atomically swapped with a previous
// report (renameat2 RENAME_EXCHANGE), which is then removed.
std::optional<std::string> replace_folder(const fs::path& built, const fs::path& out) {
    std::error_code ec;
    if (!fs::exists(out, ec)) {
        fs::rename(built, out, ec);
        return ec ? std::optional(fmt::format("{}: cannot put the report in place: {}",
                                              out.string(), ec.message()))
                  : std::nullopt;
    }
    if (::renameat2(AT_FDCWD, built.c_str(), AT_FDCWD, out.c_str(), RENAME_EXCHANGE) != 0) {
        // A file system without the exchange: move the old report aside first.
        const fs::path old = built.string() + ".old";
        fs::rename(out, old, ec);
        if (!ec) {
            fs::rename(built, out, ec);
        }
        if (ec) {
            return fmt::format("{}: cannot put the report in place: {}", out.string(),
                               ec.message());
        }
        fs::remove_all(old, ec);
        return std::nullopt;
    }
    fs::remove_all(built, ec); // now the previous report
    return std::nullopt;
}

// The temporary folder a report of `out` is built in by process `pid`.
std::string building_name(const fs::path& out, pid_t pid) {
    return fmt::format(".{}.building-{}", out.filename().string(), static_cast<long>(pid));
}

// Removes what reports of `out` killed before they finished left (their process is gone).
void remove_stale_builds(const fs::path& out) {
    std::error_code ec;
    const std::string prefix = "." + out.filename().string() + ".building-";
    for (const auto& entry : fs::directory_iterator(out.parent_path(), ec)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(prefix, 0) != 0) {
            continue;
        }
        const std::string digits = name.substr(prefix.size());
        const long pid = std::strtol(digits.c_str(), nullptr, 10);
        if (pid == static_cast<long>(::getpid()) ||
            (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) {
            fs::remove_all(entry.path(), ec);
        }
    }
}

struct ReportOptions {
    std::string dir, out;
};

// A report is built in a temporary folder beside its destination and put in place when it is
// complete (swapped atomically with the previous report), so a failed or killed report leaves
// the previous one or none, never a mix.
int run_report(const ReportOptions& opt) {
    std::optional<fs::path> building;
    auto clean = [&] {
        if (building) {
            std::error_code ec;
            fs::remove_all(*building, ec);
        }
    };
    try {
        const results::Store store = results::Store::open(opt.dir);
        const fs::path out = fs::absolute(opt.out.empty() ? store.path().parent_path() / "report"
                                                          : fs::path(opt.out))
                                 .lexically_normal();
        const sim::ReportKind* kind = sim::find_report_kind(store.info().kind);
        if (kind == nullptr) {
            fmt::print(stderr,
                       "culture report: error: {} holds a `{}` study, which has no report "
                       "(known kinds: {})\n",
                       base::printable(opt.dir), base::printable(store.info().kind),
                       sim::report_kind_names());
            return 1;
        }
        study::check_store_strategies(store); // a report's work grows with their pairs
        if (auto refusal = check_report_folder(out, store.path())) {
            fmt::print(stderr, "culture report: error: {}\n", base::printable(*refusal));
            return 2;
        }
        building = out.parent_path() / building_name(out, ::getpid());
        std::error_code ec;
        remove_stale_builds(out);
        fs::create_directories(*building / "data", ec);
        if (ec) {
            fmt::print(stderr, "culture report: error: {}: cannot create the folder: {}\n",
                       base::printable(building->string()), ec.message());
            return 2;
        }
        if (store.done_units().empty()) {
            results::write_text(*building / "summary.md",
                                fmt::format("# Report of a `{}` study\n\nThe store holds no "
                                            "finished unit yet: nothing to report.\n",
                                            store.info().kind));
            fmt::print(stderr, "culture report: {} holds no finished unit: the report says so\n",
                       base::printable(opt.dir));
        } else {
            std::optional<model::Culture> compiled; // a culture study's, replayed
            const study::StudyCulture culture = store.info().kind == "culture"
                                                    ? replayable_culture(store, compiled)
                                                    : study::StudyCulture{};
            results::ReportOutput output = results::ReportOutput::folder(*building);
            kind->render(store, output, culture);
        }
        if (auto error = replace_folder(*building, out)) {
            fmt::print(stderr, "culture report: error: {}\n", base::printable(*error));
            clean();
            return 2;
        }
        building.reset();
        fmt::print(stderr, "report of the `{}` study in {}: {}\n", store.info().kind,
                   base::printable(opt.dir), base::printable((out / "summary.md").string()));
        return 0;
    } catch (const results::StoreError& e) {
        clean();
        fmt::print(stderr, "culture report: error: {}\n", base::printable(e.what()));
        return e.exit_status(); // 1 a bad store, 2 one that cannot be written
    } catch (...) {
        clean();
        throw;
    }
}

} // namespace

void register_export_results(CLI::App& app, Context& ctx) {
    auto opt = std::make_shared<ExportOptions>();
    CLI::App* cmd =
        app.add_subcommand("export-results", "Export a table of a study's results store as CSV");
    cmd->add_option("dir", opt->dir, "The study's output folder (or its results.sqlite)")
        ->required();
    cmd->add_option("--csv", opt->csv, "Write the table to this CSV file (- for standard output)");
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
