// Compile-time benchmark: compiles each .culture file given on the command line several times
// (parse, check, expansion, bytecode: the whole of compile_file) and prints the median, the
// fastest and the slowest run, in wall-clock time and in this process's CPU time (the figure to
// trust on a shared, loaded machine). Not a test: a figure for the README and for the lead.
//
//   bench_compile [--reps N] [--no-warnings] FILE...
//
// tests/bench/gen_culture.py writes the large generated culture (10,000 arguments).

#include "culture/compiler/compile.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <time.h>
#include <vector>

namespace {

struct Options {
    int reps = 11;
    bool warnings = true;
    std::vector<std::string> files;
};

bool parse_options(int argc, char** argv, Options& options) {
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--reps" && i + 1 < argc) {
            options.reps = std::max(1, std::atoi(argv[++i]));
        } else if (arg == "--no-warnings") {
            options.warnings = false;
        } else if (arg.starts_with("--")) {
            return false;
        } else {
            options.files.emplace_back(arg);
        }
    }
    return !options.files.empty();
}

double milliseconds_since(std::chrono::steady_clock::time_point start) {
    const auto elapsed = std::chrono::steady_clock::now() - start;
    return std::chrono::duration<double, std::milli>(elapsed).count();
}

// CPU time consumed by this process so far, in milliseconds.
double process_cpu_milliseconds() {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) / 1e6;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

// Compiles `path` options.reps times; false if it does not compile.
bool bench_file(const std::string& path, const Options& options) {
    culture::compiler::CompileOptions compile_options;
    compile_options.warnings = options.warnings;
    std::vector<double> times, cpu_times;
    times.reserve(static_cast<std::size_t>(options.reps));
    cpu_times.reserve(static_cast<std::size_t>(options.reps));
    std::size_t arguments = 0, nodes = 0, attacks = 0, code_bytes = 0;
    for (int rep = 0; rep < options.reps; ++rep) {
        const auto start = std::chrono::steady_clock::now();
        const double cpu_start = process_cpu_milliseconds();
        const culture::compiler::CompileOutput out =
            culture::compiler::compile_file(path, compile_options);
        cpu_times.push_back(process_cpu_milliseconds() - cpu_start);
        times.push_back(milliseconds_since(start));
        if (!out.ok()) {
            std::fprintf(stderr, "%s does not compile:\n%s", path.c_str(), out.render().c_str());
            return false;
        }
        arguments = out.culture->arguments.size();
        nodes = out.culture->nodes.size();
        attacks = out.culture->node_attacks.size();
        code_bytes = out.culture->code.size();
    }
    const auto [fastest, slowest] = std::minmax_element(times.begin(), times.end());
    const std::string name = std::filesystem::path(path).filename().string();
    std::printf("%-26s %6zu args %6zu nodes %7zu attacks %7zu code bytes | median %8.2f ms"
                " (min %8.2f, max %8.2f), cpu median %8.2f ms  [%d runs%s]\n",
                name.c_str(), arguments, nodes, attacks, code_bytes, median(times), *fastest,
                *slowest, median(cpu_times), options.reps, options.warnings ? "" : ", no warnings");
    return true;
}

} // namespace

int main(int argc, char** argv) {
    Options options;
    if (!parse_options(argc, argv, options)) {
        std::fprintf(stderr, "usage: bench_compile [--reps N] [--no-warnings] FILE...\n");
        return 2;
    }
    bool ok = true;
    for (const std::string& file : options.files) {
        ok = bench_file(file, options) && ok;
    }
    return ok ? 0 : 1;
}
