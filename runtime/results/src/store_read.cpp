// Reading a results store: its parameters, facts, units done and rows, each value checked against
// its column (a store read may be anyone's file).

#include "store_impl.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>

namespace culture::results {

namespace fs = std::filesystem;

using detail::Statement;
using detail::value_kind;

const RunInfo& Store::info() const {
    return impl_->info;
}
const fs::path& Store::path() const {
    return impl_->path;
}

const Param& Store::require(std::string_view name) const {
    const Param* p = impl_->info.param(name);
    if (p == nullptr) {
        throw StoreError(fmt::format("{}: the store records no parameter `{}` (an old or damaged "
                                     "store)",
                                     impl_->path.string(), name));
    }
    return *p;
}

std::vector<std::string> Store::require_list(std::string_view name) const {
    std::vector<std::string> items = split_list(require(name).value);
    if (items.empty() ||
        std::any_of(items.begin(), items.end(), [](const std::string& s) { return s.empty(); })) {
        throw StoreError(fmt::format("{}: parameter `{}` = '{}' is not a list of names",
                                     impl_->path.string(), name, require(name).value));
    }
    return items;
}

double Store::require_number(std::string_view name) const {
    const std::string& text = require(name).value;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(v)) {
        throw StoreError(fmt::format("{}: parameter `{}` = '{}' is not a number",
                                     impl_->path.string(), name, text));
    }
    return v;
}

std::vector<std::int64_t> Store::done_units() const {
    std::vector<std::int64_t> out;
    Statement s = impl_->prepare("SELECT unit FROM units ORDER BY unit");
    while (s.step()) {
        out.push_back(s.integer(0, "a unit number"));
    }
    return out;
}

std::optional<std::string> Store::fact(const std::string& key) const {
    Statement s = impl_->prepare("SELECT value FROM run WHERE key = ?");
    s.bind(1, key);
    if (s.step()) {
        return s.text(0, "fact " + key);
    }
    return std::nullopt;
}

void Store::scan(const std::string& table, void (*visit)(void*, const RowView&),
                 void* state) const {
    const Impl& m = *impl_;
    const std::size_t t = m.info.table_position(table);
    const TableSchema& schema = m.info.tables[t];
    Statement s = impl_->prepare(m.select_rows(schema));
    std::vector<std::int64_t> row(schema.width());
    // Magnitudes summed per column: a reader's sums cannot overflow (kMaxColumnSum).
    std::vector<std::uint64_t> sums(schema.width(), 0);
    while (s.step()) {
        for (std::size_t c = 0; c < row.size(); ++c) {
            const int col = static_cast<int>(c);
            if (s.type(col) != SQLITE_INTEGER) {
                m.bad_value(schema, c, s.raw_integer(0),
                            fmt::format("{} where an integer belongs", value_kind(s.type(col))));
            }
            row[c] = s.raw_integer(col);
            m.check_value(t, c, row[c], row[0]);
            if (schema.at(c).type != ColumnType::Hash) {
                const std::uint64_t magnitude =
                    row[c] < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(row[c])
                               : static_cast<std::uint64_t>(row[c]);
                sums[c] += std::min<std::uint64_t>(magnitude, std::uint64_t{1} << 63);
                if (sums[c] >= static_cast<std::uint64_t>(kMaxColumnSum)) {
                    m.bad_value(schema, c, row[0],
                                "the column's values add up to more than 2^62 over the rows");
                }
            }
        }
        visit(state, RowView(schema, row));
    }
}

std::vector<std::int64_t> Store::rows(const std::string& table) const {
    std::vector<std::int64_t> out;
    for_each_row(table, [&](const RowView& row) {
        out.insert(out.end(), row.cells().begin(), row.cells().end());
    });
    return out;
}

// The error for a bad value read from table t.
void Store::Impl::bad_value(const TableSchema& t, std::size_t c, std::int64_t unit,
                            const std::string& what) const {
    throw StoreError(fmt::format("{}: table `{}`, column `{}`, unit {}: {} (a damaged "
                                 "store)",
                                 path.string(), t.name, t.at(c).name, unit, what));
}

void Store::Impl::check_value(std::size_t table, std::size_t c, std::int64_t v,
                              std::int64_t unit) const {
    const TableSchema& t = info.tables[table];
    const Column& col = t.at(c);
    if (col.special && v == *col.special) {
        return;
    }
    switch (col.type) {
    case ColumnType::Hash:
        return;
    case ColumnType::Index:
        if (v < 0 || static_cast<std::uint64_t>(v) >= list_sizes[table][c]) {
            bad_value(t, c, unit,
                      fmt::format("index {}, but parameter `{}` names {}", v, col.list,
                                  list_sizes[table][c]));
        }
        return;
    case ColumnType::Integer:
    case ColumnType::Fixed:
        if (v < col.min || v > col.max) {
            bad_value(t, c, unit, fmt::format("{} is outside {}..{}", v, col.min, col.max));
        }
        return;
    }
}

std::string Store::Impl::select_rows(const TableSchema& t) const {
    std::vector<std::string> cols = t.key_names();
    for (const std::string& v : t.value_names()) {
        cols.push_back(v);
    }
    // Only rows of units marked done count: a unit's rows and its `units` entry are
    // committed together, so other rows are debris of a damaged store.
    return fmt::format("SELECT {} FROM {} WHERE {} IN (SELECT unit FROM units) ORDER BY {}",
                       join(cols), t.name, t.keys[0].name, join(t.key_names()));
}

} // namespace culture::results
