#pragma once
// `culture report` for the boat study (kind "sim", study.h): CSV tables under out/data, figures,
// out/summary.md.

#include "culture/results/store.h"

#include <filesystem>

namespace culture::sim {

void render_report(const results::Store& store, const std::filesystem::path& out);

} // namespace culture::sim
