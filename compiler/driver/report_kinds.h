#pragma once
// The study kinds `culture report` knows: each renders its figures and summary.md into an output
// folder from a results store. A new kind (its library's render function) is one line in
// report_kinds.cpp.

#include "culture/results/store.h"

#include <filesystem>
#include <string>

namespace culture::driver {

struct ReportKind {
    const char* kind; // as recorded in the store by the study
    void (*render)(const results::Store& store, const std::filesystem::path& out);
};

const ReportKind* find_report_kind(const std::string& kind);
std::string report_kind_names();

} // namespace culture::driver
