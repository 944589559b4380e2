#include "report_kinds.h"

#include "culture/sim/report.h"
#include "culture/sim/study.h"
#include "culture/study/study.h"

#include <iterator>

namespace culture::driver {

namespace {

// One line per study kind.
const ReportKind kKinds[] = {
    {"random", study::report_random},
    {"culture", study::report_culture},
    {"tournament", study::report_tournament},
    {culture::sim::kStudyKind, culture::sim::render_report}, // culture sim --trials
};

} // namespace

const ReportKind* find_report_kind(const std::string& kind) {
    for (const ReportKind& k : kKinds) {
        if (k.render != nullptr && kind == k.kind) {
            return &k;
        }
    }
    return nullptr;
}

std::string report_kind_names() {
    std::string out;
    for (const ReportKind& k : kKinds) {
        if (k.render != nullptr) {
            out += (out.empty() ? "" : ", ") + std::string(k.kind);
        }
    }
    return out.empty() ? "none" : out;
}

} // namespace culture::driver
