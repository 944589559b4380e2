#include "report_kinds.h"

#include "commands.h"
#include "culture/model/serialize.h"
#include "culture/sim/report.h"
#include "culture/sim/study.h"
#include "culture/study/study.h"

#include <fmt/format.h>
#include <iterator>
#include <system_error>

namespace culture::driver {

namespace {

// A culture study's report replays the study's culture to measure what cutting a cost does: the
// file the store names, compiled again, if it still is the culture studied (same content hash).
void report_culture_study(const results::Store& store, const std::filesystem::path& out) {
    const std::string file = store.fact("culture").value_or("");
    const std::string hash = store.require("culture_hash").value;
    std::optional<model::Culture> culture;
    study::StudyCulture source;
    std::error_code error;
    if (file.empty() || !std::filesystem::is_regular_file(file, error)) {
        source.missing = fmt::format("the culture file `{}` the study read is not found from "
                                     "here (run the report where the study ran)",
                                     file);
    } else if (culture = load_culture(file, Context{}, nullptr, false); !culture) {
        source.missing = fmt::format("`{}` does not compile now", file);
    } else if (fmt::format("{:016x}", model::content_hash(*culture)) != hash) {
        source.missing = fmt::format("`{}` has changed since the study (its content hash is not "
                                     "the store's {})",
                                     file, hash);
    } else {
        source.culture = &*culture;
    }
    study::report_culture(store, out, source);
}

// One line per study kind.
const ReportKind kKinds[] = {
    {"random", study::report_random},
    {"culture", report_culture_study},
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
