#pragma once
// Running a fairness study: `culture study random|culture|tournament` (the driver parses the
// options and compiles the culture; this library does the rest) and the reports of the three
// kinds for `culture report`.

#include "culture/model/culture.h"
#include "culture/results/report.h"
#include "culture/results/store.h"
#include "culture/study/options.h"

#include <filesystem>

namespace culture::study {

// Runs the study into options.out (validated options; `culture` for the culture and tournament
// kinds, null for random). Prints progress (stderr, a terminal, not --quiet) and a last line
// with the timings. Throws base::Error (a store or input error) for the driver to print.
int run_study(const StudyOptions& options, const model::Culture* culture);

// Whether this executable sends units over MPI: true in `culture-mpi` only (see
// runtime/study/CMakeLists.txt); run_study with options.mpi needs it.
bool mpi_linked();

// Checks that a culture can be studied: a motion to open dialogues with, a population to draw
// agents from (or features that can all be drawn). Returns the problem, naming the culture.
std::optional<std::string> check_culture(const model::Culture& culture, const std::string& file);

// The culture's arguments as recorded in the store's facts for reports: one line per argument,
// "name<TAB>hypothesis cost<TAB>fact cost".
std::string argument_table(const model::Culture& culture);

// Reports (`culture report`): CSV tables under out/data, figures (PNG + SVG) and out/summary.md.
void report_random(const results::Store& store, results::ReportOutput& out);
// The culture a culture study's report replays to measure what cutting a cost does, or why
// there is none (the file recorded in the store is gone or has changed since the study).
struct StudyCulture {
    const model::Culture* culture = nullptr;
    std::string missing;
};
void report_culture(const results::Store& store, results::ReportOutput& out,
                    const StudyCulture& culture);
void report_tournament(const results::Store& store, results::ReportOutput& out);

} // namespace culture::study
