#include "culture/sim/report_kinds.h"

#include "culture/sim/report.h"
#include "culture/sim/study.h"

#include <fmt/format.h>

namespace culture::sim {

namespace {

void report_random(const results::Store& store, results::ReportOutput& out,
                   const study::StudyCulture&) {
    study::report_random(store, out);
}

void report_tournament(const results::Store& store, results::ReportOutput& out,
                       const study::StudyCulture&) {
    study::report_tournament(store, out);
}

void report_boats(const results::Store& store, results::ReportOutput& out,
                  const study::StudyCulture&) {
    render_report(store, out);
}

// One line per study kind.
const ReportKind kKinds[] = {
    {"random", report_random},
    {"culture", study::report_culture},
    {"tournament", report_tournament},
    {kStudyKind, report_boats}, // culture sim --trials
};

} // namespace

const ReportKind* find_report_kind(const std::string& kind) {
    for (const ReportKind& k : kKinds) {
        if (kind == k.kind) {
            return &k;
        }
    }
    return nullptr;
}

std::string report_kind_names() {
    std::string out;
    for (const ReportKind& k : kKinds) {
        out += (out.empty() ? "" : ", ") + std::string(k.kind);
    }
    return out;
}

std::vector<results::DataTable> report_tables(const results::Store& store) {
    const ReportKind* kind = find_report_kind(store.info().kind);
    if (kind == nullptr) {
        throw results::StoreError(fmt::format("{} holds a `{}` study, which has no report (known "
                                              "kinds: {})",
                                              store.path().string(), store.info().kind,
                                              report_kind_names()));
    }
    if (store.done_units().empty()) {
        return {};
    }
    results::ReportOutput out = results::ReportOutput::tables_only();
    // No culture to replay: the counterfactual is a sentence of the summary, not a table.
    kind->render(store, out, study::StudyCulture{nullptr, "tables only"});
    return out.tables();
}

} // namespace culture::sim
