#include "culture/results/export.h"

#include <fmt/format.h>
#include <fstream>

namespace culture::results {

namespace fs = std::filesystem;

namespace {

class Output {
  public:
    explicit Output(const fs::path& path) : path_(path), out_(path, std::ios::binary) {
        if (!out_) {
            throw StoreError(fmt::format("{}: cannot write the file", path.string()));
        }
    }
    std::ofstream& stream() { return out_; }
    void close() {
        out_.close();
        if (!out_) {
            std::error_code ec;
            fs::remove(path_, ec);
            throw StoreError(
                fmt::format("{}: writing failed (disk full?); nothing was kept", path_.string()));
        }
    }

  private:
    fs::path path_;
    std::ofstream out_;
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
    file.stream() << join(header, ",") << '\n';
    std::string line;
    store.for_each_row(table, [&](std::span<const std::int64_t> row) {
        line.clear();
        for (std::size_t c = 0; c < row.size(); ++c) {
            line += c == 0 ? "" : ",";
            line += std::to_string(row[c]);
        }
        file.stream() << line << '\n';
    });
    file.close();
}

void write_csv(const fs::path& out, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows) {
    Output file(out);
    auto line = [&](const std::vector<std::string>& cells) {
        for (std::size_t c = 0; c < cells.size(); ++c) {
            file.stream() << (c == 0 ? "" : ",") << csv_cell(cells[c]);
        }
        file.stream() << '\n';
    };
    line(header);
    for (const auto& row : rows) {
        line(row);
    }
    file.close();
}

void write_text(const fs::path& out, const std::string& text) {
    Output file(out);
    file.stream() << text;
    file.close();
}

} // namespace culture::results
