#pragma once
// Every study kind's report, by the kind its store records: the fairness studies (runtime/study:
// random, culture, tournament) and the boat study (report.h). The one dispatch that `culture
// report` and the Python module (culture.Results.report()) both go through; it lives here, in
// the one library that links both sides. A new kind is one line in report_kinds.cpp.

#include "culture/results/report.h"
#include "culture/results/store.h"
#include "culture/study/study.h"

#include <string>
#include <vector>

namespace culture::sim {

struct ReportKind {
    const char* kind; // as recorded in the store by the study
    // `culture`: the culture a culture study's report replays (study.h); the others ignore it.
    void (*render)(const results::Store& store, results::ReportOutput& out,
                   const study::StudyCulture& culture);
};

const ReportKind* find_report_kind(const std::string& kind);
std::string report_kind_names(); // "random, culture, ..."

// The derived tables of the store's report (data/*.csv of `culture report`), without its
// figures and summary; none for a store without a finished unit. Throws results::StoreError
// for a kind without a report (naming the known ones) or a damaged store.
std::vector<results::DataTable> report_tables(const results::Store& store);

} // namespace culture::sim
