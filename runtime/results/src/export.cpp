#include "culture/results/export.h"

#include "culture/io/file.h"

#include <fmt/format.h>

namespace culture::results {

namespace fs = std::filesystem;

namespace {

// A file built in memory and written atomically on commit (runtime/io: temporary, sync,
// rename), so a failed export leaves no partial file and the old one, if any, intact.
class Output {
  public:
    explicit Output(fs::path path) : path_(std::move(path)) {}
    std::string& text() { return text_; }
    void commit() {
        if (auto error = io::write_file(path_, text_)) {
            throw StoreError(error->message + "; nothing was written");
        }
    }

  private:
    fs::path path_;
    std::string text_;
};

std::string csv_cell(const std::string& cell) {
    if (cell.find_first_of(",\"\n") == std::string::npos) {
        return cell;
    }
    std::string quoted = "\"";
    for (char c : cell) {
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return quoted + "\"";
}

} // namespace

void export_csv(const Store& store, const std::string& table, const fs::path& out) {
    const TableSchema* schema = store.info().table(table);
    if (schema == nullptr) {
        std::vector<std::string> names;
        for (const TableSchema& t : store.info().tables) {
            names.push_back(t.name);
        }
        throw StoreError(fmt::format("{}: no table '{}' (tables: {})", store.path().string(), table,
                                     join(names)));
    }
    Output file(out);
    std::vector<std::string> header = schema->keys;
    header.insert(header.end(), schema->values.begin(), schema->values.end());
    file.text() += join(header, ",");
    file.text() += '\n';
    std::string line;
    store.for_each_row(table, [&](std::span<const std::int64_t> row) {
        line.clear();
        for (std::size_t c = 0; c < row.size(); ++c) {
            line += c == 0 ? "" : ",";
            line += std::to_string(row[c]);
        }
        file.text() += line;
        file.text() += '\n';
    });
    file.commit();
}

void write_csv(const fs::path& out, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows) {
    Output file(out);
    auto line = [&](const std::vector<std::string>& cells) {
        for (std::size_t c = 0; c < cells.size(); ++c) {
            file.text() += c == 0 ? "" : ",";
            file.text() += csv_cell(cells[c]);
        }
        file.text() += '\n';
    };
    line(header);
    for (const auto& row : rows) {
        line(row);
    }
    file.commit();
}

void write_text(const fs::path& out, const std::string& text) {
    Output file(out);
    file.text() = text;
    file.commit();
}

} // namespace culture::results
