// Declarations of tables and columns, and the building of a unit's rows by column name
// (store.h).

#include "culture/results/store.h"

#include <algorithm>
#include <fmt/format.h>

namespace culture::results {

Column count(std::string name) {
    Column c;
    c.name = std::move(name);
    c.max = kMaxCount;
    return c;
}

Column integer(std::string name, std::int64_t min, std::int64_t max) {
    Column c;
    c.name = std::move(name);
    c.min = min;
    c.max = max;
    return c;
}

Column fixed(std::string name, int decimals, std::string unit, std::int64_t min) {
    Column c;
    c.name = std::move(name);
    c.type = ColumnType::Fixed;
    c.decimals = decimals;
    c.unit = std::move(unit);
    c.min = min;
    return c;
}

Column index(std::string name, std::string list) {
    Column c = count(std::move(name));
    c.type = ColumnType::Index;
    c.list = std::move(list);
    return c;
}

Column hash(std::string name) {
    Column c = count(std::move(name));
    c.type = ColumnType::Hash;
    c.min = std::numeric_limits<std::int64_t>::min();
    return c;
}

Column with_special(Column column, std::int64_t value, std::string label) {
    column.special = value;
    column.special_label = std::move(label);
    return column;
}

const Column& TableSchema::at(std::size_t position) const {
    return position < keys.size() ? keys[position] : values.at(position - keys.size());
}

ColumnId TableSchema::column(std::string_view column_name) const {
    for (std::size_t c = 0; c < width(); ++c) {
        if (at(c).name == column_name) {
            return {c};
        }
    }
    throw StoreError(fmt::format("table `{}` has no column `{}` (its columns: {})", name,
                                 column_name, join(key_names()) + ", " + join(value_names())));
}

std::vector<std::string> TableSchema::key_names() const {
    std::vector<std::string> out;
    for (const Column& c : keys) {
        out.push_back(c.name);
    }
    return out;
}

std::vector<std::string> TableSchema::value_names() const {
    std::vector<std::string> out;
    for (const Column& c : values) {
        out.push_back(c.name);
    }
    return out;
}

const Param* RunInfo::param(std::string_view name) const {
    for (const Param& p : params) {
        if (p.name == name) {
            return &p;
        }
    }
    return nullptr;
}

const TableSchema* RunInfo::table(std::string_view name) const {
    for (const TableSchema& t : tables) {
        if (t.name == name) {
            return &t;
        }
    }
    return nullptr;
}

std::size_t RunInfo::table_position(std::string_view name) const {
    for (std::size_t t = 0; t < tables.size(); ++t) {
        if (tables[t].name == name) {
            return t;
        }
    }
    std::vector<std::string> names;
    for (const TableSchema& t : tables) {
        names.push_back(t.name);
    }
    throw StoreError(
        fmt::format("the `{}` study has no table `{}` (tables: {})", kind, name, join(names)));
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
    std::string out;
    for (const std::string& item : items) {
        if (!out.empty()) {
            out += separator;
        }
        out += item;
    }
    return out;
}

std::vector<std::string> split_list(const std::string& text) {
    std::vector<std::string> out;
    if (text.empty()) {
        return out;
    }
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = text.find(',', start);
        out.push_back(text.substr(start, comma - start));
        if (comma == std::string::npos) {
            return out;
        }
        start = comma + 1;
    }
}

UnitRows::UnitRows(const RunInfo& info, std::int64_t unit_number)
    : unit(unit_number), rows(info.tables.size()), info_(&info) {}

UnitRows::Row UnitRows::row(std::string_view table) {
    if (info_ == nullptr) {
        throw std::logic_error("UnitRows::row on rows built without a schema");
    }
    finish();
    const std::size_t t = info_->table_position(table);
    rows[t].resize(rows[t].size() + info_->tables[t].width(), 0);
    open_table_ = t;
    open_set_ = 0;
    open_ = true;
    return Row(*this, t);
}

UnitRows::Row& UnitRows::Row::set(std::string_view column, std::int64_t value) {
    const TableSchema& schema = unit_->info_->tables[table_];
    const std::size_t c = schema.column(column).position;
    const std::uint64_t bit = std::uint64_t{1} << c;
    if (!unit_->open_ || unit_->open_table_ != table_ || (unit_->open_set_ & bit) != 0) {
        throw std::logic_error(
            fmt::format("table {}: column {} set twice or after the row", schema.name, column));
    }
    unit_->open_set_ |= bit;
    std::vector<std::int64_t>& flat = unit_->rows[table_];
    flat[flat.size() - schema.width() + c] = value;
    return *this;
}

void UnitRows::finish() {
    if (!open_) {
        return;
    }
    open_ = false;
    const TableSchema& schema = info_->tables[open_table_];
    for (std::size_t c = 0; c < schema.width(); ++c) {
        if ((open_set_ & (std::uint64_t{1} << c)) == 0) {
            throw std::logic_error(fmt::format("table {}: a row of unit {} leaves column {} unset",
                                               schema.name, unit, schema.at(c).name));
        }
    }
}

} // namespace culture::results
