// The schema of a results store: written into a new store, read back and checked on open,
// and compared with what a study declares (store.h, README.md).

#include "store_impl.h"

#include <algorithm>
#include <fmt/format.h>

namespace culture::results {

namespace fs = std::filesystem;

using detail::check_identifier;
using detail::is_identifier;
using detail::Statement;
using detail::type_of;

namespace detail {

void check_schema(const RunInfo& info) {
    if (info.tables.empty()) {
        throw StoreError("a study needs at least one table");
    }
    for (const TableSchema& t : info.tables) {
        check_identifier(t.name);
        for (std::size_t c = 0; c < t.width(); ++c) {
            check_identifier(t.at(c).name);
        }
        if (t.keys.empty()) {
            throw StoreError(fmt::format("table {} has no key column", t.name));
        }
        if (t.width() > 64) {
            throw StoreError(fmt::format("table {} has more than 64 columns", t.name));
        }
    }
}

// The schema of a new store, written into `db` in one transaction.
void write_schema(Store::Impl& impl, const RunInfo& info) {
    impl.exec("BEGIN");
    impl.exec(fmt::format("PRAGMA application_id = {}", kApplicationId));
    impl.exec(fmt::format("PRAGMA user_version = {}", kFormatVersion));
    impl.exec("CREATE TABLE run (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
    impl.exec("CREATE TABLE params (position INTEGER PRIMARY KEY, name TEXT UNIQUE NOT NULL, "
              "value TEXT NOT NULL, may_differ INTEGER NOT NULL)");
    impl.exec("CREATE TABLE tables (position INTEGER PRIMARY KEY, name TEXT UNIQUE NOT NULL, "
              "key_columns INTEGER NOT NULL)");
    impl.exec("CREATE TABLE columns (tbl TEXT NOT NULL, position INTEGER NOT NULL, name TEXT NOT "
              "NULL, type TEXT NOT NULL, min INTEGER NOT NULL, max INTEGER NOT NULL, decimals "
              "INTEGER NOT NULL, unit TEXT NOT NULL, list TEXT NOT NULL, special INTEGER, "
              "special_label TEXT NOT NULL, PRIMARY KEY (tbl, position)) WITHOUT ROWID");
    impl.exec("CREATE TABLE units (unit INTEGER PRIMARY KEY)");
    Statement fact = impl.prepare("INSERT INTO run VALUES ('kind', ?)");
    fact.bind(1, info.kind);
    fact.step();
    Statement param = impl.prepare("INSERT INTO params VALUES (?, ?, ?, ?)");
    std::int64_t position = 0;
    for (const Param& p : info.params) {
        param.bind(1, position++);
        param.bind(2, p.name);
        param.bind(3, p.value);
        param.bind(4, p.may_differ_in_merge ? 1 : 0);
        param.step();
        param.reset();
    }
    Statement table = impl.prepare("INSERT INTO tables VALUES (?, ?, ?)");
    Statement column = impl.prepare("INSERT INTO columns VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    position = 0;
    for (const TableSchema& t : info.tables) {
        table.bind(1, position++);
        table.bind(2, t.name);
        table.bind(3, static_cast<std::int64_t>(t.keys.size()));
        table.step();
        table.reset();
        std::string columns, keys;
        for (std::size_t c = 0; c < t.width(); ++c) {
            const Column& col = t.at(c);
            column.bind(1, t.name);
            column.bind(2, static_cast<std::int64_t>(c));
            column.bind(3, col.name);
            column.bind(4, std::string(column_type_name(col.type)));
            column.bind(5, col.min);
            column.bind(6, col.max);
            column.bind(7, col.decimals);
            column.bind(8, col.unit);
            column.bind(9, col.list);
            if (col.special) {
                column.bind(10, *col.special);
            } else {
                column.bind_null(10);
            }
            column.bind(11, col.special_label);
            column.step();
            column.reset();
            columns += col.name + " INTEGER NOT NULL, ";
            if (c < t.keys.size()) {
                keys += (keys.empty() ? "" : ", ") + col.name;
            }
        }
        impl.exec(fmt::format("CREATE TABLE {} ({}PRIMARY KEY ({})) WITHOUT ROWID", t.name, columns,
                              keys));
    }
    impl.exec("COMMIT");
}

} // namespace detail

// The file is a culture store of this format, whole by SQLite's check.
void Store::Impl::check_identity() {
    std::int64_t application = 0;
    try {
        application = pragma("application_id");
    } catch (const StoreError& e) {
        throw StoreError(
            fmt::format("{}: not a culture results store ({})", path.string(), e.what()));
    }
    if (application != kApplicationId) {
        if (application != 0) {
            throw StoreError(fmt::format("{}: not a culture results store (its "
                                         "application_id is 0x{:08x}, culture's is 0x{:08x})",
                                         path.string(), application, kApplicationId));
        }
        Statement old = prepare("SELECT count(*) FROM sqlite_schema WHERE name = 'run'");
        old.step();
        if (old.integer(0, "sqlite_schema") != 0) {
            throw StoreError(fmt::format(
                "{}: a results store of format version 1 (written by an older culture); "
                "this culture reads format version {}: rerun the study to read it here",
                path.string(), kFormatVersion));
        }
        throw StoreError(fmt::format("{}: not a culture results store (no culture "
                                     "application_id: an empty or foreign SQLite file)",
                                     path.string()));
    }
    const std::int64_t version = pragma("user_version");
    if (version != kFormatVersion) {
        throw StoreError(
            fmt::format("{}: results store format version {}; this culture "
                        "reads version {}{}",
                        path.string(), version, kFormatVersion,
                        version > kFormatVersion ? " (written by a newer culture)" : ""));
    }
    Statement check = prepare("PRAGMA quick_check");
    if (check.step()) {
        const std::string verdict = check.text(0, "PRAGMA quick_check");
        if (verdict != "ok") {
            throw StoreError(fmt::format("{}: the store is damaged (SQLite's integrity "
                                         "check: {}); restore it from a copy or rerun the "
                                         "study",
                                         path.string(), verdict));
        }
    }
}

Column Store::Impl::read_column(Statement& s, const std::string& table) {
    const std::string where = fmt::format("column metadata of table `{}`", table);
    Column c;
    c.name = s.text(0, where);
    if (!is_identifier(c.name)) {
        throw StoreError(fmt::format("{}: table `{}` has a column named '{}' (a damaged "
                                     "store)",
                                     path.string(), table, c.name));
    }
    const std::string type = s.text(1, where);
    const std::optional<ColumnType> t = type_of(type);
    if (!t) {
        throw StoreError(fmt::format("{}: table `{}`, column `{}` has the unknown type '{}'",
                                     path.string(), table, c.name, type));
    }
    c.type = *t;
    c.min = s.integer(2, where);
    c.max = s.integer(3, where);
    const std::int64_t decimals = s.integer(4, where);
    if (decimals < 0 || decimals > 18) {
        throw StoreError(fmt::format("{}: table `{}`, column `{}`: {} decimals", path.string(),
                                     table, c.name, decimals));
    }
    c.decimals = static_cast<int>(decimals);
    c.unit = s.text(5, where);
    c.list = s.text(6, where);
    if (s.type(7) != SQLITE_NULL) {
        c.special = s.integer(7, where);
    }
    c.special_label = s.text(8, where);
    return c;
}

void Store::Impl::read_info() {
    check_identity();
    Statement kind = prepare("SELECT value FROM run WHERE key = 'kind'");
    if (!kind.step()) {
        throw StoreError(
            fmt::format("{}: the store records no study kind (a damaged store)", path.string()));
    }
    info.kind = kind.text(0, "the study kind");
    Statement params = prepare("SELECT name, value, may_differ FROM params ORDER BY position");
    while (params.step()) {
        info.params.push_back({params.text(0, "a parameter name"),
                               params.text(1, "a parameter value"),
                               params.integer(2, "a parameter's may_differ") != 0});
    }
    Statement tables = prepare("SELECT name, key_columns FROM tables ORDER BY position");
    Statement columns = prepare("SELECT name, type, min, max, decimals, unit, list, special, "
                                "special_label FROM columns WHERE tbl = ? ORDER BY position");
    while (tables.step()) {
        TableSchema t;
        t.name = tables.text(0, "a table name");
        if (!is_identifier(t.name)) {
            throw StoreError(
                fmt::format("{}: a table named '{}' (a damaged store)", path.string(), t.name));
        }
        const std::int64_t keys = tables.integer(1, "table " + t.name + "'s key_columns");
        columns.bind(1, t.name);
        std::vector<Column> all;
        while (columns.step()) {
            all.push_back(read_column(columns, t.name));
        }
        columns.reset();
        if (keys < 1 || static_cast<std::size_t>(keys) > all.size() || all.size() > 64) {
            throw StoreError(fmt::format("{}: table `{}` declares {} key columns of {} (a "
                                         "damaged store)",
                                         path.string(), t.name, keys, all.size()));
        }
        t.keys.assign(all.begin(), all.begin() + keys);
        t.values.assign(all.begin() + keys, all.end());
        info.tables.push_back(std::move(t));
    }
    if (info.tables.empty()) {
        throw StoreError(
            fmt::format("{}: the store declares no table (a damaged store)", path.string()));
    }
    check_tables_exist();
    resolve_lists();
}

// Every declared table exists with the declared columns, in order.
void Store::Impl::check_tables_exist() {
    for (const TableSchema& t : info.tables) {
        Statement s = prepare(fmt::format("SELECT name FROM pragma_table_info('{}')", t.name));
        std::vector<std::string> found;
        while (s.step()) {
            found.push_back(s.text(0, "a column of " + t.name));
        }
        if (found.empty()) {
            throw StoreError(fmt::format("{}: table `{}` is declared but missing (the store "
                                         "is not whole: rerun the study)",
                                         path.string(), t.name));
        }
        std::vector<std::string> declared = t.key_names();
        for (const std::string& v : t.value_names()) {
            declared.push_back(v);
        }
        if (found != declared) {
            std::string which;
            for (const std::string& c : declared) {
                if (std::find(found.begin(), found.end(), c) == found.end()) {
                    which = fmt::format("column `{}` is missing", c);
                    break;
                }
            }
            throw StoreError(fmt::format("{}: table `{}`: {} (declared: {}; found: {}; a "
                                         "damaged store)",
                                         path.string(), t.name,
                                         which.empty() ? "its columns differ" : which,
                                         join(declared), join(found)));
        }
    }
}

void Store::Impl::resolve_lists() {
    list_sizes.clear();
    for (const TableSchema& t : info.tables) {
        std::vector<std::size_t> sizes(t.width(), 0);
        for (std::size_t c = 0; c < t.width(); ++c) {
            const Column& col = t.at(c);
            if (col.type != ColumnType::Index) {
                continue;
            }
            const Param* p = info.param(col.list);
            if (p == nullptr) {
                throw StoreError(fmt::format("{}: table `{}`, column `{}` indexes the "
                                             "parameter `{}`, which the store does not "
                                             "record (a damaged store)",
                                             path.string(), t.name, col.name, col.list));
            }
            sizes[c] = split_list(p->value).size();
        }
        list_sizes.push_back(std::move(sizes));
    }
}

void Store::expect_tables(const std::vector<TableSchema>& declared) const {
    const RunInfo& mine = impl_->info;
    const std::string where = impl_->path.string();
    for (const TableSchema& want : declared) {
        const TableSchema* have = mine.table(want.name);
        if (have == nullptr) {
            throw StoreError(fmt::format("{}: the `{}` study has no table `{}` (an old or "
                                         "damaged store)",
                                         where, mine.kind, want.name));
        }
        if (have->keys.size() != want.keys.size()) {
            throw StoreError(fmt::format("{}: table `{}` has {} key columns, the study declares "
                                         "{}",
                                         where, want.name, have->keys.size(), want.keys.size()));
        }
        for (std::size_t c = 0; c < want.width(); ++c) {
            const Column& w = want.at(c);
            if (c >= have->width() || have->at(c).name != w.name) {
                throw StoreError(fmt::format(
                    "{}: table `{}`: column {} is `{}`, the study declares `{}`", where, want.name,
                    c + 1, c < have->width() ? have->at(c).name : "(none)", w.name));
            }
            if (!(have->at(c) == w)) {
                throw StoreError(fmt::format("{}: table `{}`, column `{}` means something else "
                                             "than the study declares (stored {}, declared {})",
                                             where, want.name, w.name,
                                             column_type_name(have->at(c).type),
                                             column_type_name(w.type)));
            }
        }
        if (have->width() != want.width()) {
            throw StoreError(fmt::format("{}: table `{}` has the extra column `{}`", where,
                                         want.name, have->at(want.width()).name));
        }
    }
    for (const TableSchema& have : mine.tables) {
        if (std::none_of(declared.begin(), declared.end(),
                         [&](const TableSchema& t) { return t.name == have.name; })) {
            throw StoreError(fmt::format("{}: the store has the table `{}`, which the `{}` study "
                                         "does not declare",
                                         where, have.name, mine.kind));
        }
    }
}

} // namespace culture::results
