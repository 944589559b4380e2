#pragma once
// The bridge from `culture report` to its plotting scripts: plots/plot.py of this library,
// found in $CULTURE_REPORT_SCRIPTS when set, else in share/culture/plots beside the executable
// (installed, or the build tree's link to this folder: culture/base/resources.h), draws the
// figures of one study kind with matplotlib, from the CSV tables the report wrote, as PNG and
// SVG. One Python module per kind
// (plots/kinds/<kind>.py), so a new study kind adds its figures in one file.

#include <filesystem>
#include <string>
#include <vector>

namespace culture::results {

// The interpreter: $CULTURE_PYTHON, else /usr/bin/python3 (Debian's, which has matplotlib),
// else python3 on PATH.
std::string python_interpreter();

// Runs `plot.py KIND DATA_DIR OUT_DIR` and checks that every expected figure (file names under
// OUT_DIR, without extension) exists as .png and .svg afterwards. Throws StoreError naming the
// missing piece (no python, no matplotlib, a failed script, a figure not written).
void run_plots(const std::string& kind, const std::filesystem::path& data_dir,
               const std::filesystem::path& out_dir, const std::vector<std::string>& figures);

} // namespace culture::results
