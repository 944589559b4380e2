// The SQLite results store (see store.h for the layout and the guarantees, README.md for the
// checks made on open).

#include "culture/results/store.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <set>
#include <sqlite3.h>
#include <system_error>
#include <unistd.h>
#include <xxhash.h>

namespace culture::results {

namespace fs = std::filesystem;

namespace {

// Names of tables and columns are spliced into SQL, and a store read may be anyone's file:
// allow identifiers only.
bool is_identifier(const std::string& name) {
    return !name.empty() && name.size() <= 64 &&
           !std::isdigit(static_cast<unsigned char>(name[0])) &&
           std::all_of(name.begin(), name.end(), [](char c) {
               return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
           });
}

void check_identifier(const std::string& name) {
    if (!is_identifier(name)) {
        throw StoreError(fmt::format("'{}' is not a valid table or column name", name));
    }
}

const char* type_name(ColumnType type) {
    switch (type) {
    case ColumnType::Integer:
        return "integer";
    case ColumnType::Fixed:
        return "fixed";
    case ColumnType::Index:
        return "index";
    case ColumnType::Hash:
        return "hash";
    }
    return "?";
}

std::optional<ColumnType> type_of(const std::string& name) {
    for (ColumnType t :
         {ColumnType::Integer, ColumnType::Fixed, ColumnType::Index, ColumnType::Hash}) {
        if (name == type_name(t)) {
            return t;
        }
    }
    return std::nullopt;
}

// Whose fault an SQLite failure is (culture/base/error.h): the system's when it would not let
// the store be written (exit 2, like every "cannot write"), else the store's content (exit 1).
base::Fault fault_of(int code) {
    switch (code & 0xFF) {
    case SQLITE_FULL:
    case SQLITE_READONLY:
    case SQLITE_CANTOPEN:
    case SQLITE_IOERR:
        return base::Fault::Io;
    default:
        return base::Fault::Input;
    }
}

// What to tell the user for an SQLite failure.
std::string advice(int code) {
    switch (code & 0xFF) {
    case SQLITE_FULL:
        return "the disk is full (free space, then rerun with --resume: committed units are kept)";
    case SQLITE_READONLY:
        return "the store is read-only (choose a writable --out)";
    case SQLITE_CANTOPEN:
        return "cannot open the file (does the folder exist and is it writable?)";
    case SQLITE_IOERR:
        return "an I/O error (is the disk full or failing? committed units are kept)";
    case SQLITE_NOTADB:
        return "the file is not a results store";
    case SQLITE_CORRUPT:
        return "the store is damaged";
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
        return "another process is writing this store";
    default:
        return "";
    }
}

std::string failure(const fs::path& path, const std::string& message, int code) {
    const std::string why = advice(code);
    return fmt::format("{}: {}{}", path.string(), message, why.empty() ? "" : " (" + why + ")");
}

const char* value_kind(int sqlite_type) {
    switch (sqlite_type) {
    case SQLITE_TEXT:
        return "a text value";
    case SQLITE_FLOAT:
        return "a real number";
    case SQLITE_BLOB:
        return "a blob";
    case SQLITE_NULL:
        return "NULL";
    default:
        return "an integer";
    }
}

class Statement {
  public:
    Statement(sqlite3* db, const std::string& sql, const fs::path& path) : path_(&path) {
        int rc = sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr);
        if (rc != SQLITE_OK) {
            throw StoreError(failure(path, sqlite3_errmsg(db), sqlite3_extended_errcode(db)),
                             fault_of(sqlite3_extended_errcode(db)));
        }
    }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    Statement(Statement&& o) noexcept : stmt_(o.stmt_), path_(o.path_) { o.stmt_ = nullptr; }
    ~Statement() { sqlite3_finalize(stmt_); }
    void bind(int i, std::int64_t v) { check_bind(sqlite3_bind_int64(stmt_, i, v)); }
    void bind(int i, const std::string& v) {
        check_bind(
            sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
    }
    void bind_null(int i) { check_bind(sqlite3_bind_null(stmt_, i)); }
    // True while there is a row.
    bool step() {
        int rc = sqlite3_step(stmt_);
        if (rc == SQLITE_ROW) {
            return true;
        }
        if (rc != SQLITE_DONE) {
            sqlite3* db = sqlite3_db_handle(stmt_);
            const int code = sqlite3_extended_errcode(db);
            const std::string message = failure(*path_, sqlite3_errmsg(db), code);
            sqlite3_reset(stmt_);
            throw StoreError(message, fault_of(code));
        }
        return false;
    }
    void reset() {
        sqlite3_reset(stmt_);
        sqlite3_clear_bindings(stmt_);
    }
    int type(int col) const { return sqlite3_column_type(stmt_, col); }
    std::int64_t raw_integer(int col) const { return sqlite3_column_int64(stmt_, col); }
    // A value the store's own metadata must hold: `what` names it in the error.
    std::int64_t integer(int col, const std::string& what) const {
        if (type(col) != SQLITE_INTEGER) {
            throw StoreError(fmt::format("{}: {} is {}, not an integer (a damaged store)",
                                         path_->string(), what, value_kind(type(col))));
        }
        return raw_integer(col);
    }
    std::string text(int col, const std::string& what) const {
        if (type(col) != SQLITE_TEXT) {
            throw StoreError(fmt::format("{}: {} is {}, not text (a damaged store)",
                                         path_->string(), what, value_kind(type(col))));
        }
        const auto* p = sqlite3_column_text(stmt_, col);
        return std::string(reinterpret_cast<const char*>(p),
                           static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)));
    }
    std::optional<std::string> optional_text(int col, const std::string& what) const {
        if (type(col) == SQLITE_NULL) {
            return std::nullopt;
        }
        return text(col, what);
    }

  private:
    void check_bind(int rc) {
        if (rc != SQLITE_OK) {
            sqlite3* db = sqlite3_db_handle(stmt_);
            throw StoreError(failure(*path_, std::string("binding a value: ") + sqlite3_errstr(rc),
                                     sqlite3_extended_errcode(db)));
        }
    }
    sqlite3_stmt* stmt_ = nullptr;
    const fs::path* path_;
};

// A URI for sqlite3_open_v2 (SQLITE_OPEN_URI): the path percent-encoded.
std::string file_uri(const fs::path& path, const std::string& query) {
    const std::string abs = fs::absolute(path).string();
    std::string out = "file:";
    for (char c : abs) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~') {
            out += c;
        } else {
            out += fmt::format("%{:02X}", u);
        }
    }
    return out + (query.empty() ? "" : "?" + query);
}

// The byte a writer locks (an open-file-description lock, far beyond SQLite's own lock bytes
// at 1 GiB), so one process writes a store at a time and a second is refused at once.
constexpr off_t kWriterLockByte = off_t{1} << 40;

} // namespace

const char* column_type_name(ColumnType type) {
    return type_name(type);
}

struct Store::Impl {
    fs::path path;
    sqlite3* db = nullptr;
    RunInfo info;
    std::vector<UnitRows> queue;
    std::set<std::int64_t> queued;
    bool in_transaction = false;
    bool writable = false;
    int lock_fd = -1;
    // Per table and column: the size of the list an Index column indexes.
    std::vector<std::vector<std::size_t>> list_sizes;

    ~Impl() {
        if (db != nullptr) {
            if (in_transaction) {
                sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
            }
            bool switched = false;
            if (writable) {
                // Leave the store in rollback-journal mode: readers then open it read-only
                // without creating -wal/-shm files (it fails harmlessly while a reader has it
                // open).
                sqlite3_busy_timeout(db, 200);
                sqlite3_exec(
                    db, "PRAGMA journal_mode = DELETE",
                    [](void* out, int, char** values, char**) {
                        *static_cast<bool*>(out) =
                            values[0] != nullptr && std::string(values[0]) == "delete";
                        return 0;
                    },
                    &switched, nullptr);
            }
            sqlite3_close(db);
            if (switched) {
                // The switch checkpointed the log under an exclusive lock, so no connection
                // uses it; SQLite leaves the files behind when a read-only connection had
                // mapped them (a report during the run).
                std::error_code ec;
                fs::remove(path.string() + "-wal", ec);
                fs::remove(path.string() + "-shm", ec);
            }
        }
        if (lock_fd >= 0) {
            ::close(lock_fd); // after sqlite3_close
        }
    }

    void exec(const std::string& sql) {
        char* error = nullptr;
        int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
        if (rc != SQLITE_OK) {
            std::string message = error != nullptr ? error : sqlite3_errstr(rc);
            sqlite3_free(error);
            throw StoreError(failure(path, message, sqlite3_extended_errcode(db)),
                             fault_of(sqlite3_extended_errcode(db)));
        }
    }
    Statement prepare(const std::string& sql) { return Statement(db, sql, path); }
    std::int64_t pragma(const std::string& name) {
        Statement s = prepare("PRAGMA " + name);
        if (!s.step()) {
            throw StoreError(fmt::format("{}: PRAGMA {} gave nothing", path.string(), name));
        }
        return s.integer(0, "PRAGMA " + name);
    }

    void open_uri(const std::string& uri, int flags, const StoreOptions& options) {
        if (db != nullptr) {
            sqlite3_close(db);
            db = nullptr;
        }
        int rc = sqlite3_open_v2(uri.c_str(), &db, flags | SQLITE_OPEN_URI,
                                 options.vfs.empty() ? nullptr : options.vfs.c_str());
        if (rc != SQLITE_OK) {
            const std::string message =
                fmt::format("cannot open the results store: {}",
                            db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc));
            throw StoreError(failure(path, message, rc), fault_of(rc));
        }
        sqlite3_extended_result_codes(db, 1);
        sqlite3_busy_timeout(db, 5000);
    }

    // One writer at a time: refused at once, not after seconds of computing.
    void lock_for_writing() {
        lock_fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
        if (lock_fd < 0) {
            throw StoreError(fmt::format("{}: cannot open the store for writing: {}", path.string(),
                                         std::strerror(errno)),
                             base::Fault::Io);
        }
        struct flock lock {};
        lock.l_type = F_WRLCK;
        lock.l_whence = SEEK_SET;
        lock.l_start = kWriterLockByte;
        lock.l_len = 1;
        if (::fcntl(lock_fd, F_OFD_SETLK, &lock) != 0) {
            if (errno == EAGAIN || errno == EACCES) {
                throw StoreError(fmt::format("{}: another process is writing this store (a "
                                             "running study, --resume or merge); wait for it to "
                                             "finish or choose another --out",
                                             path.string()));
            }
            throw StoreError(
                fmt::format("{}: cannot lock the store: {}", path.string(), std::strerror(errno)),
                base::Fault::Io);
        }
        writable = true;
    }

    // The file is a culture store of this format, whole by SQLite's check.
    void check_identity() {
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

    Column read_column(Statement& s, const std::string& table) {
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

    void read_info() {
        check_identity();
        Statement kind = prepare("SELECT value FROM run WHERE key = 'kind'");
        if (!kind.step()) {
            throw StoreError(fmt::format("{}: the store records no study kind (a damaged store)",
                                         path.string()));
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
    void check_tables_exist() {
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

    void resolve_lists() {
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

    // The error for a bad value read from table t.
    [[noreturn]] void bad_value(const TableSchema& t, std::size_t c, std::int64_t unit,
                                const std::string& what) const {
        throw StoreError(fmt::format("{}: table `{}`, column `{}`, unit {}: {} (a damaged "
                                     "store)",
                                     path.string(), t.name, t.at(c).name, unit, what));
    }

    void check_value(std::size_t table, std::size_t c, std::int64_t v, std::int64_t unit) const {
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

    std::string select_rows(const TableSchema& t) const {
        std::vector<std::string> cols = t.key_names();
        for (const std::string& v : t.value_names()) {
            cols.push_back(v);
        }
        // Only rows of units marked done count: a unit's rows and its `units` entry are
        // committed together, so other rows are debris of a damaged store.
        return fmt::format("SELECT {} FROM {} WHERE {} IN (SELECT unit FROM units) ORDER BY {}",
                           join(cols), t.name, t.keys[0].name, join(t.key_names()));
    }

    void write_rows(const UnitRows& unit, std::vector<Statement>& inserts, Statement& done) {
        for (std::size_t t = 0; t < info.tables.size(); ++t) {
            const std::size_t width = info.tables[t].width();
            const std::vector<std::int64_t>& flat = unit.rows[t];
            for (std::size_t r = 0; r < flat.size(); r += width) {
                for (std::size_t c = 0; c < width; ++c) {
                    inserts[t].bind(static_cast<int>(c + 1), flat[r + c]);
                }
                inserts[t].step();
                inserts[t].reset();
            }
        }
        done.bind(1, unit.unit);
        done.step();
        done.reset();
    }
};

Store::Store(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Store::Store(Store&&) noexcept = default;
Store& Store::operator=(Store&&) noexcept = default;
Store::~Store() = default;

namespace {

fs::path store_path(const fs::path& dir) {
    return dir / kStoreFile;
}

void make_folder(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        throw StoreError(
            fmt::format("{}: cannot create the output folder: {}", dir.string(), ec.message()),
            base::Fault::Io);
    }
}

// A store path that names a folder (a directory called results.sqlite) is no store.
void refuse_directory(const fs::path& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
        throw StoreError(fmt::format("{} is a folder, not a results store file", path.string()));
    }
}

void apply_options(Store::Impl& impl, const StoreOptions& options) {
    impl.exec("PRAGMA journal_mode = WAL");
    impl.exec("PRAGMA synchronous = NORMAL");
    if (options.max_pages) {
        impl.exec(fmt::format("PRAGMA max_page_count = {}", *options.max_pages));
    }
}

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
            column.bind(4, std::string(type_name(col.type)));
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

// Removes a file and the journals SQLite may have left beside it.
void remove_with_journals(const fs::path& path) {
    std::error_code ec;
    for (const char* suffix : {"", "-journal", "-wal", "-shm"}) {
        fs::remove(fs::path(path.string() + suffix), ec);
    }
}

} // namespace

Store Store::create(const fs::path& dir, const RunInfo& info, const StoreOptions& options) {
    check_schema(info);
    make_folder(dir);
    const fs::path final_path = store_path(dir);
    refuse_directory(final_path);
    std::error_code ec;
    if (fs::exists(final_path, ec)) {
        throw StoreError(fmt::format("{} already holds a results store: pass --resume to "
                                     "continue it, or choose another --out",
                                     dir.string()));
    }
    // Build the schema under a temporary name, then link it to its name: a failure (a full disk)
    // leaves no store, and of two runs creating one store exactly one wins.
    const fs::path temporary =
        dir / fmt::format(".{}.creating-{}", kStoreFile, static_cast<long>(::getpid()));
    remove_with_journals(temporary);
    {
        auto building = std::make_unique<Impl>();
        building->path = temporary;
        try {
            building->open_uri(file_uri(temporary, ""), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                               options);
            building->exec("PRAGMA journal_mode = DELETE");
            if (options.max_pages) {
                building->exec(fmt::format("PRAGMA max_page_count = {}", *options.max_pages));
            }
            write_schema(*building, info);
            if (sqlite3_close(building->db) != SQLITE_OK) {
                throw StoreError(fmt::format("{}: cannot close the new store", temporary.string()),
                                 base::Fault::Io);
            }
            building->db = nullptr;
        } catch (const StoreError& e) {
            building.reset();
            remove_with_journals(temporary);
            throw StoreError(fmt::format("{}: cannot create the results store: {}",
                                         final_path.string(), e.what()),
                             e.fault());
        }
    }
    if (::link(temporary.c_str(), final_path.c_str()) != 0) {
        const int error = errno;
        remove_with_journals(temporary);
        if (error == EEXIST) {
            throw StoreError(fmt::format("{} already holds a results store: pass --resume to "
                                         "continue it, or choose another --out",
                                         dir.string()));
        }
        throw StoreError(fmt::format("{}: cannot create the results store: {}", final_path.string(),
                                     std::strerror(error)),
                         base::Fault::Io);
    }
    remove_with_journals(temporary);
    auto impl = std::make_unique<Impl>();
    impl->path = final_path;
    impl->lock_for_writing();
    impl->open_uri(file_uri(final_path, ""), SQLITE_OPEN_READWRITE, options);
    apply_options(*impl, options);
    impl->info = info;
    impl->resolve_lists();
    return Store(std::move(impl));
}

Store Store::resume(const fs::path& dir, const RunInfo& info, const StoreOptions& options) {
    auto impl = std::make_unique<Impl>();
    impl->path = store_path(dir);
    refuse_directory(impl->path);
    std::error_code ec;
    if (!fs::exists(impl->path, ec)) {
        // Nothing to resume: a fresh run.
        return create(dir, info, options);
    }
    if (fs::is_regular_file(impl->path, ec) && fs::file_size(impl->path, ec) == 0 && !ec) {
        // An empty file holds nothing (older versions left one when the disk was full at
        // creation): the run starts afresh.
        impl->lock_for_writing();
        fs::remove(impl->path, ec);
        impl.reset();
        return create(dir, info, options);
    }
    impl->lock_for_writing();
    impl->open_uri(file_uri(impl->path, ""), SQLITE_OPEN_READWRITE, options);
    impl->read_info();
    apply_options(*impl, options);
    const RunInfo& stored = impl->info;
    if (stored.kind != info.kind) {
        throw StoreError(fmt::format("--resume: {} holds a `{}` study, not `{}`", dir.string(),
                                     stored.kind, info.kind));
    }
    std::vector<std::string> differ;
    for (const Param& p : info.params) {
        const Param* old = stored.param(p.name);
        if (old == nullptr) {
            differ.push_back(fmt::format("{} (not recorded; now {})", p.name, p.value));
        } else if (old->value != p.value) {
            differ.push_back(fmt::format("{} (stored {}, now {})", p.name, old->value, p.value));
        }
    }
    for (const Param& p : stored.params) {
        if (info.param(p.name) == nullptr) {
            differ.push_back(fmt::format("{} (stored {}, now absent)", p.name, p.value));
        }
    }
    if (!differ.empty()) {
        throw StoreError(fmt::format("--resume: the parameters differ from the stored run in {}: "
                                     "{} (rerun with the stored values, or choose another --out)",
                                     dir.string(), join(differ, "; ")));
    }
    Store store(std::move(impl));
    try {
        store.expect_tables(info.tables);
    } catch (const StoreError& e) {
        throw StoreError(fmt::format("--resume: {} was written by another version of the study "
                                     "({})",
                                     dir.string(), e.what()));
    }
    // A resumed run adds to what is there: every stored value must be sound first.
    for (const TableSchema& t : store.info().tables) {
        store.for_each_row(t.name, [](const RowView&) {});
    }
    return store;
}

Store Store::open(const fs::path& dir, const StoreOptions& options) {
    auto impl = std::make_unique<Impl>();
    std::error_code ec;
    impl->path = fs::is_directory(dir, ec) ? store_path(dir) : dir;
    refuse_directory(impl->path);
    if (!fs::exists(impl->path, ec)) {
        throw StoreError(fmt::format("{}: no results store here (run `culture study ... --out {}` "
                                     "first)",
                                     dir.string(), dir.string()));
    }
    // Read-only, so a reader never writes; on a read-only file system (or a read-only file
    // whose journal SQLite could not create) a store without a write-ahead log is immutable.
    try {
        impl->open_uri(file_uri(impl->path, "mode=ro"), SQLITE_OPEN_READONLY, options);
        impl->read_info();
    } catch (const StoreError&) {
        const int code = impl->db != nullptr ? sqlite3_extended_errcode(impl->db) : 0;
        const bool cannot_open =
            (code & 0xFF) == SQLITE_CANTOPEN || (code & 0xFF) == SQLITE_READONLY;
        if (!cannot_open || fs::exists(impl->path.string() + "-wal", ec)) {
            throw;
        }
        impl->info = RunInfo{};
        impl->open_uri(file_uri(impl->path, "immutable=1"), SQLITE_OPEN_READONLY, options);
        impl->read_info();
    }
    return Store(std::move(impl));
}

const RunInfo& Store::info() const {
    return impl_->info;
}
const fs::path& Store::path() const {
    return impl_->path;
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
                                             where, want.name, w.name, type_name(have->at(c).type),
                                             type_name(w.type)));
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

void Store::add(UnitRows rows) {
    rows.finish();
    const RunInfo& info = impl_->info;
    if (rows.rows.size() != info.tables.size()) {
        throw StoreError(fmt::format("{}: unit {} has rows for {} tables, the study declares {}",
                                     impl_->path.string(), rows.unit, rows.rows.size(),
                                     info.tables.size()));
    }
    for (std::size_t t = 0; t < info.tables.size(); ++t) {
        const std::size_t width = info.tables[t].width();
        const std::vector<std::int64_t>& flat = rows.rows[t];
        if (flat.size() % width != 0) {
            throw StoreError(
                fmt::format("table {}: a row needs {} values", info.tables[t].name, width));
        }
        for (std::size_t r = 0; r < flat.size(); r += width) {
            if (flat[r] != rows.unit) {
                throw StoreError(fmt::format("table {}: a row of unit {} among the rows of unit "
                                             "{}",
                                             info.tables[t].name, flat[r], rows.unit));
            }
            for (std::size_t c = 0; c < width; ++c) {
                impl_->check_value(t, c, flat[r + c], rows.unit);
            }
        }
    }
    impl_->queued.insert(rows.unit);
    impl_->queue.push_back(std::move(rows));
}

std::size_t Store::pending() const {
    return impl_->queue.size();
}

void Store::commit() {
    Impl& s = *impl_;
    if (s.queue.empty()) {
        return;
    }
    auto drop_queue = [&] {
        s.queue.clear();
        s.queued.clear();
    };
    try {
        std::vector<Statement> inserts;
        for (const TableSchema& t : s.info.tables) {
            std::string marks;
            for (std::size_t c = 0; c < t.width(); ++c) {
                marks += c == 0 ? "?" : ", ?";
            }
            inserts.push_back(s.prepare(fmt::format("INSERT INTO {} VALUES ({})", t.name, marks)));
        }
        Statement done = s.prepare("INSERT INTO units VALUES (?)");
        s.exec("BEGIN IMMEDIATE");
        s.in_transaction = true;
        for (const UnitRows& unit : s.queue) {
            s.write_rows(unit, inserts, done);
        }
        s.exec("COMMIT");
        s.in_transaction = false;
    } catch (const StoreError&) {
        if (s.in_transaction) {
            sqlite3_exec(s.db, "ROLLBACK", nullptr, nullptr, nullptr);
            s.in_transaction = false;
        }
        drop_queue();
        throw;
    }
    drop_queue();
}

void Store::set_fact(const std::string& key, const std::string& value) {
    Statement s = impl_->prepare("INSERT OR REPLACE INTO run VALUES (?, ?)");
    s.bind(1, key);
    s.bind(2, value);
    s.step();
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

std::uint64_t Store::content_digest() const {
    XXH3_state_t* state = XXH3_createState();
    XXH3_64bits_reset(state);
    auto text = [&](const std::string& s) {
        XXH3_64bits_update(state, s.data(), s.size() + 1); // with the terminator as separator
    };
    auto number = [&](std::int64_t v) { XXH3_64bits_update(state, &v, sizeof v); };
    try {
        const RunInfo& info = impl_->info;
        text(info.kind);
        for (const Param& p : info.params) {
            if (!p.may_differ_in_merge) {
                text(p.name);
                text(p.value);
            }
        }
        for (std::int64_t unit : done_units()) {
            number(unit);
        }
        // Names only (what format 1 hashed): a digest is about results, and equal digests of
        // format 1 and 2 stores of one study mean equal results.
        for (const TableSchema& t : info.tables) {
            text(t.name);
            text(join(t.key_names(), ","));
            text(join(t.value_names(), ","));
            for_each_row(t.name, [&](const RowView& row) {
                XXH3_64bits_update(state, row.cells().data(), row.cells().size_bytes());
            });
        }
    } catch (...) {
        XXH3_freeState(state);
        throw;
    }
    const std::uint64_t digest = XXH3_64bits_digest(state);
    XXH3_freeState(state);
    return digest;
}

void Store::check_mergeable(const Store& other) const {
    const RunInfo& mine = impl_->info;
    const RunInfo& theirs = other.info();
    const std::string where = other.path().string();
    if (mine.kind != theirs.kind) {
        throw StoreError(
            fmt::format("{} holds a `{}` study, not `{}`", where, theirs.kind, mine.kind));
    }
    std::vector<std::string> differ;
    auto compare = [&](const RunInfo& a, const RunInfo& b, bool a_is_mine) {
        for (const Param& p : a.params) {
            const Param* o = b.param(p.name);
            if (p.may_differ_in_merge || (o != nullptr && o->value == p.value)) {
                continue;
            }
            if (o == nullptr || a_is_mine) {
                differ.push_back(
                    fmt::format("{} ({} vs {})", p.name, a_is_mine ? p.value : "absent",
                                a_is_mine ? (o == nullptr ? "absent" : o->value) : p.value));
            }
        }
    };
    compare(mine, theirs, true);
    compare(theirs, mine, false); // both ways, like --resume
    if (!differ.empty()) {
        throw StoreError(
            fmt::format("{}: cannot merge, parameters differ: {}", where, join(differ, "; ")));
    }
    if (mine.tables != theirs.tables) {
        try {
            other.expect_tables(mine.tables);
        } catch (const StoreError& e) {
            throw StoreError(fmt::format("cannot merge: {}", e.what()), e.fault());
        }
        throw StoreError(fmt::format("{}: cannot merge, its tables differ", where));
    }
}

std::size_t Store::merge_from(const fs::path& other_dir) {
    const Store other = Store::open(other_dir);
    const std::size_t copied = merge_from(other);
    commit();
    return copied;
}

std::size_t Store::merge_from(const Store& other) {
    check_mergeable(other);
    const RunInfo& mine = impl_->info;
    const std::vector<std::int64_t> have = done_units();
    std::vector<UnitRows> units;
    for (std::int64_t unit : other.done_units()) {
        if (!std::binary_search(have.begin(), have.end(), unit) && impl_->queued.count(unit) == 0) {
            UnitRows u;
            u.unit = unit;
            u.rows.resize(mine.tables.size());
            units.push_back(std::move(u));
        }
    }
    // Rows come ordered by key, whose first column is the unit: bucket them per unit.
    for (std::size_t t = 0; t < mine.tables.size(); ++t) {
        other.for_each_row(mine.tables[t].name, [&](const RowView& row) {
            const std::int64_t unit = row.cells()[0];
            auto it =
                std::lower_bound(units.begin(), units.end(), unit,
                                 [](const UnitRows& u, std::int64_t v) { return u.unit < v; });
            if (it != units.end() && it->unit == unit) {
                it->rows[t].insert(it->rows[t].end(), row.cells().begin(), row.cells().end());
            }
        });
    }
    const std::size_t copied = units.size();
    for (UnitRows& u : units) {
        add(std::move(u));
    }
    return copied;
}

} // namespace culture::results
