#include "culture/results/export.h"

#include "culture/io/file.h"

#include <cstdio>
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
            throw StoreError(error->message + "; nothing was written", base::Fault::Io);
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

namespace {

std::string column_header(const Column& column) {
    return column.type == ColumnType::Fixed && !column.unit.empty()
               ? fmt::format("{} ({})", column.name, column.unit)
               : column.name;
}

std::string cell_text(const Column& column, std::int64_t value,
                      const std::vector<std::string>& names) {
    if (column.special && value == *column.special) {
        return column.special_label;
    }
    switch (column.type) {
    case ColumnType::Index:
        return names.at(static_cast<std::size_t>(value)); // checked by the store's reader
    case ColumnType::Hash:
        return fmt::format("{:016x}", static_cast<std::uint64_t>(value));
    case ColumnType::Fixed: {
        if (column.decimals == 0) {
            return std::to_string(value);
        }
        // Exactly: the integer's digits with the point put back.
        std::uint64_t scale = 1;
        for (int d = 0; d < column.decimals; ++d) {
            scale *= 10;
        }
        const std::uint64_t magnitude = value < 0
                                            ? std::uint64_t{0} - static_cast<std::uint64_t>(value)
                                            : static_cast<std::uint64_t>(value);
        return fmt::format("{}{}.{:0{}}", value < 0 ? "-" : "", magnitude / scale,
                           magnitude % scale, column.decimals);
    }
    case ColumnType::Integer:
        break;
    }
    return std::to_string(value);
}

} // namespace

void export_csv(const Store& store, const std::string& table, const fs::path& out) {
    std::string text = table_csv(store, table);
    if (out == "-") {
        if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() ||
            std::fflush(stdout) != 0) {
            throw StoreError("cannot write the CSV to standard output");
        }
        return;
    }
    Output file(out);
    file.text() = std::move(text);
    file.commit();
}

std::string table_csv(const Store& store, const std::string& table) {
    const TableSchema* schema = store.info().table(table);
    if (schema == nullptr) {
        std::vector<std::string> names;
        for (const TableSchema& t : store.info().tables) {
            names.push_back(t.name);
        }
        throw StoreError(fmt::format("{}: no table '{}' (tables: {})", store.path().string(), table,
                                     join(names)));
    }
    // The names each Index column stands for.
    std::vector<std::vector<std::string>> names(schema->width());
    std::vector<std::string> header;
    for (std::size_t c = 0; c < schema->width(); ++c) {
        const Column& column = schema->at(c);
        if (column.type == ColumnType::Index) {
            names[c] = store.require_list(column.list);
        }
        header.push_back(csv_cell(column_header(column)));
    }
    std::string text = join(header, ",") + '\n';
    store.for_each_row(table, [&](const RowView& row) {
        for (std::size_t c = 0; c < row.cells().size(); ++c) {
            text += c == 0 ? "" : ",";
            text += csv_cell(cell_text(schema->at(c), row.cells()[c], names[c]));
        }
        text += '\n';
    });
    return text;
}

std::string csv_text(const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows) {
    std::string text;
    auto line = [&](const std::vector<std::string>& cells) {
        for (std::size_t c = 0; c < cells.size(); ++c) {
            text += c == 0 ? "" : ",";
            text += csv_cell(cells[c]);
        }
        text += '\n';
    };
    line(header);
    for (const auto& row : rows) {
        line(row);
    }
    return text;
}

void write_csv(const fs::path& out, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows) {
    Output file(out);
    file.text() = csv_text(header, rows);
    file.commit();
}

void write_text(const fs::path& out, const std::string& text) {
    Output file(out);
    file.text() = text;
    file.commit();
}

} // namespace culture::results
