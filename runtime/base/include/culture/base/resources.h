#pragma once
// Where the running toolchain finds its data (the stdlib, the plotting scripts, the examples):
// beside the executable, never at a path compiled in, so that an installed or copied tree
// works wherever it is put. The data folder is the first `share/culture` found in the
// executable's folder or one of its four nearest ancestors:
//   installed (GNU layout)   PREFIX/bin/culture  ->  PREFIX/share/culture
//   build tree               build/culture       ->  build/share/culture (links made by CMake
//                            build/tests/.../x   ->  build/share/culture  to the source folders)
// The environment variables that override a resource are read by its user (CULTURE_PATH in the
// compiler, CULTURE_REPORT_SCRIPTS and CULTURE_PYTHON in culture_results).

#include <filesystem>
#include <string_view>
#include <system_error>

namespace culture::base {

// The folder holding the running executable (/proc/self/exe resolved), or an empty path when
// the system does not say.
inline std::filesystem::path executable_dir() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path{} : exe.parent_path();
}

namespace resources_detail {

// The installed tree puts bin/ one level below the prefix; a test binary of the build tree
// sits up to four levels below build/ (build/tests/unit/compiler/compiler_tests).
constexpr int kAncestorsSearched = 4;

inline std::filesystem::path find_data_dir(const std::filesystem::path& start) {
    std::filesystem::path dir = start;
    for (int level = 0; level <= kAncestorsSearched && !dir.empty(); ++level) {
        std::error_code ec;
        const std::filesystem::path candidate = dir / "share" / "culture";
        if (std::filesystem::is_directory(candidate, ec)) {
            return candidate;
        }
        if (dir == dir.parent_path()) {
            break; // the root
        }
        dir = dir.parent_path();
    }
    return {};
}

} // namespace resources_detail

// share/culture/<name> (name: "stdlib", "plots", "examples"), links resolved (the build tree's
// name the source folders). When no data folder is found, the installed layout's candidate
// (PREFIX/share/culture/<name> for EXE_DIR = PREFIX/bin) is returned anyway, so that the
// caller's "not found" message names the place that was expected.
inline std::filesystem::path resource_dir(std::string_view name) {
    const std::filesystem::path exe_dir = executable_dir();
    // Found once per process: the executable does not move while it runs.
    static const std::filesystem::path data = resources_detail::find_data_dir(exe_dir);
    const std::filesystem::path base =
        data.empty() ? exe_dir.parent_path() / "share" / "culture" : data;
    // Resolved, so that the build tree's links name the source folders in diagnostics (as the
    // golden tests expect) and an installed tree's paths carry no `..`.
    std::error_code ec;
    const std::filesystem::path resolved = std::filesystem::weakly_canonical(base / name, ec);
    return ec ? base / name : resolved;
}

} // namespace culture::base
