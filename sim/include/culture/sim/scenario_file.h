#pragma once
// Scenario files (TOML; the format is documented in sim/README.md "Scenario files"): read,
// checked and turned into a ScenarioSpec. Every mistake is refused at its place in the file,
// "FILE:LINE:COLUMN: error: WHAT" (ScenarioError, bad input, exit 1): a TOML syntax error, an
// unknown key, a value of the wrong type or out of range, a vessel starting or heading outside the
// water or inside an obstacle, too many vessels. The scenarios shipped with culture (parade,
// crossing, overtaking, intersection, open_water) are in share/culture/scenarios.

#include "culture/base/error.h"
#include "culture/sim/scenario.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace culture::sim {

// The largest scenario file: far above any scenario's few kilobytes, far below what toml++'s tree
// of it would make of memory.
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{1} << 20;

struct ScenarioError : base::InputError {
    ScenarioError(std::string file, std::uint32_t line, std::uint32_t column, std::string what);
    std::string file;
    std::uint32_t line = 0, column = 0;
    std::string what_; // without the place
};

// Parses `text`, naming `file` in errors.
ScenarioSpec parse_scenario(std::string_view text, const std::string& file);
// Reads and parses a file (base::IoError when it cannot be read).
ScenarioSpec load_scenario(const std::filesystem::path& path);

// The shipped scenarios' folder, share/culture/scenarios.
std::filesystem::path scenarios_dir();
// The one rule of what `culture sim --scenario ARG` and Python's `culture.sim(scenario=ARG)` name:
// ARG itself when it is a file or has a folder or an extension, else the scenario ARG.toml of
// `folder` (the shipped ones: the driver's scenarios_dir(), the Python package's own). An unknown
// name is a base::UsageError that lists the scenarios of `folder` and suggests the nearest.
std::filesystem::path resolve_scenario(const std::string& arg,
                                       const std::filesystem::path& folder = scenarios_dir());
inline constexpr const char* kDefaultScenario = "parade";

} // namespace culture::sim
