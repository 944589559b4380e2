#include "culture/results/plot.h"

#include "culture/base/resources.h"
#include "culture/results/store.h"

#include <cstdlib>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

namespace culture::results {

namespace fs = std::filesystem;

std::string python_interpreter() {
    if (const char* env = std::getenv("CULTURE_PYTHON"); env != nullptr && *env != '\0') {
        return env;
    }
    if (access("/usr/bin/python3", X_OK) == 0) {
        return "/usr/bin/python3";
    }
    return "python3";
}

namespace {

fs::path script_dir() {
    if (const char* env = std::getenv("CULTURE_REPORT_SCRIPTS"); env != nullptr && *env != '\0') {
        return env;
    }
    return base::resource_dir("plots");
}

// Runs argv without a shell; returns the exit status (or -1 if it could not start).
int run(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const std::string& a : argv) {
        args.push_back(const_cast<char*>(a.c_str()));
    }
    args.push_back(nullptr);
    const pid_t pid = fork();
    if (pid < 0) {
        return -1;
    }
    if (pid == 0) {
        execvp(args[0], args.data());
        _exit(127);
    }
    int status = 0;
    if (waitpid(pid, &status, 0) < 0) {
        return -1;
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

void run_plots(const std::string& kind, const fs::path& data_dir, const fs::path& out_dir,
               const std::vector<std::string>& figures) {
    const fs::path script = script_dir() / "plot.py";
    if (!fs::exists(script)) {
        throw StoreError(
            fmt::format("the plotting script {} is missing (reinstall culture, or set "
                        "CULTURE_REPORT_SCRIPTS to a folder holding plot.py, such as the "
                        "repo's runtime/results/plots/)",
                        script.string()));
    }
    const std::string python = python_interpreter();
    for (const std::string& f : figures) {
        for (const char* ext : {".png", ".svg"}) {
            std::error_code ec;
            fs::remove(out_dir / (f + ext), ec);
        }
    }
    const int status = run({python, script.string(), kind, data_dir.string(), out_dir.string()});
    if (status == 127 || status == -1) {
        throw StoreError(fmt::format("cannot run {} (install python3 and python3-matplotlib, or "
                                     "set CULTURE_PYTHON)",
                                     python));
    }
    if (status == 3) {
        throw StoreError(fmt::format("{} has no matplotlib (install python3-matplotlib, or set "
                                     "CULTURE_PYTHON to an interpreter that has it)",
                                     python));
    }
    if (status != 0) {
        throw StoreError(fmt::format("{} {} failed (exit {}); its messages are above", python,
                                     script.string(), status));
    }
    for (const std::string& f : figures) {
        for (const char* ext : {".png", ".svg"}) {
            if (!fs::exists(out_dir / (f + ext))) {
                throw StoreError(fmt::format("the plotting script did not write {}",
                                             (out_dir / (f + ext)).string()));
            }
        }
    }
}

} // namespace culture::results
