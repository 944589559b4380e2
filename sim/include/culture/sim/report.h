#pragma once
// `culture report` for the boat study (kind "sim", study.h): CSV tables under out/data, figures,
// out/summary.md.

#include "culture/results/report.h"
#include "culture/results/store.h"

#include <filesystem>

namespace culture::sim {

void render_report(const results::Store& store, results::ReportOutput& out);

} // namespace culture::sim
