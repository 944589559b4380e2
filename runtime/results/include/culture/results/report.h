#pragma once
// Where a study kind's report goes. A report is its derived tables (the CSV files under data/
// that its figures are drawn from), its figures and summary.md; each kind's one report function
// says what they are, and the output decides what is made of them: `culture report` writes all
// of it into a folder, the Python module (culture.Results.report()) keeps only the tables. So
// both get the same tables from the same code.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace culture::results {

// A derived table: a header and rows of cells formatted as the CSV file has them.
struct DataTable {
    std::string name; // the file's stem: data/<name>.csv
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
};

class ReportOutput {
  public:
    // Everything, into `folder` (which has a data/ folder).
    static ReportOutput folder(std::filesystem::path folder);
    // The tables only, kept in memory (tables()).
    static ReportOutput tables_only();

    // Whether figures and summary.md are made (a kind may skip work only they need).
    bool renders() const { return folder_.has_value(); }
    // The folder's data/ directory (renders() only).
    std::filesystem::path data_dir() const;

    // Throws StoreError when a file cannot be written (nothing is then written).
    void table(std::string name, std::vector<std::string> header,
               std::vector<std::vector<std::string>> rows);
    // A file under data/ that is not a table (a caption the plotting script reads).
    void data_text(const std::string& file, const std::string& text);
    // Draws `figures` of `kind` from the tables (results/plot.h).
    void figures(const std::string& kind, const std::vector<std::string>& names);
    void summary(const std::string& markdown);

    // The tables, in the order the report made them (tables_only()).
    const std::vector<DataTable>& tables() const { return tables_; }

  private:
    explicit ReportOutput(std::optional<std::filesystem::path> folder)
        : folder_(std::move(folder)) {}
    std::optional<std::filesystem::path> folder_;
    std::vector<DataTable> tables_;
};

} // namespace culture::results
