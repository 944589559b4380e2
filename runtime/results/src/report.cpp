#include "culture/results/report.h"

#include "culture/results/export.h"
#include "culture/results/plot.h"

namespace culture::results {

ReportOutput ReportOutput::folder(std::filesystem::path folder) {
    return ReportOutput(std::move(folder));
}

ReportOutput ReportOutput::tables_only() {
    return ReportOutput(std::nullopt);
}

std::filesystem::path ReportOutput::data_dir() const {
    return folder_.value() / "data";
}

void ReportOutput::table(std::string name, std::vector<std::string> header,
                         std::vector<std::vector<std::string>> rows) {
    if (folder_) { // written, not kept: a report's tables can be large
        write_csv(data_dir() / (name + ".csv"), header, rows);
        return;
    }
    tables_.push_back({std::move(name), std::move(header), std::move(rows)});
}

void ReportOutput::data_text(const std::string& file, const std::string& text) {
    if (folder_) {
        write_text(data_dir() / file, text);
    }
}

void ReportOutput::figures(const std::string& kind, const std::vector<std::string>& names) {
    if (folder_) {
        run_plots(kind, data_dir(), *folder_, names);
    }
}

void ReportOutput::summary(const std::string& markdown) {
    if (folder_) {
        write_text(*folder_ / "summary.md", markdown);
    }
}

} // namespace culture::results
