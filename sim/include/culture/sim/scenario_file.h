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
// What `--scenario ARG` names: ARG itself when it is a file or has a folder or an extension,
// else the shipped scenario ARG (share/culture/scenarios/ARG.toml).
std::filesystem::path scenario_path(const std::string& arg);
inline constexpr const char* kDefaultScenario = "parade";

} // namespace culture::sim
