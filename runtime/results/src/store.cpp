// The SQLite results store (see store.h for the layout and the guarantees).

#include "culture/results/store.h"

#include <algorithm>
#include <fmt/format.h>
#include <sqlite3.h>
#include <system_error>
#include <xxhash.h>

namespace culture::results {

namespace fs = std::filesystem;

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

namespace {

// Names of tables and columns are spliced into SQL: allow identifiers only.
void check_identifier(const std::string& name) {
    const bool ok = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])) &&
                    std::all_of(name.begin(), name.end(), [](char c) {
                        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                    });
    if (!ok) {
        throw StoreError(fmt::format("'{}' is not a valid table or column name", name));
    }
}

std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= text.size() && !text.empty()) {
        std::size_t comma = text.find(',', start);
        if (comma == std::string::npos) {
            out.push_back(text.substr(start));
            break;
        }
        out.push_back(text.substr(start, comma - start));
        start = comma + 1;
    }
    return out;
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
    case SQLITE_CORRUPT:
        return "the file is not a results store";
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
        return "another process is writing this store";
    default:
        return "";
    }
}

class Statement {
  public:
    Statement(sqlite3* db, const std::string& sql, const fs::path& path) : path_(&path) {
        int rc = sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr);
        if (rc != SQLITE_OK) {
            throw StoreError(
                fmt::format("{}: {} ({})", path.string(), sqlite3_errmsg(db), advice(rc)));
        }
    }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    Statement(Statement&& o) noexcept : stmt_(o.stmt_), path_(o.path_) { o.stmt_ = nullptr; }
    ~Statement() { sqlite3_finalize(stmt_); }
    void bind(int i, std::int64_t v) { sqlite3_bind_int64(stmt_, i, v); }
    void bind(int i, const std::string& v) {
        sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    }
    // True while there is a row.
    bool step() {
        int rc = sqlite3_step(stmt_);
        if (rc == SQLITE_ROW) {
            return true;
        }
        if (rc != SQLITE_DONE) {
            sqlite3* db = sqlite3_db_handle(stmt_);
            std::string message = fmt::format("{}: {}", path_->string(), sqlite3_errmsg(db));
            const std::string why = advice(sqlite3_extended_errcode(db));
            sqlite3_reset(stmt_);
            throw StoreError(why.empty() ? message : message + " (" + why + ")");
        }
        return false;
    }
    void reset() {
        sqlite3_reset(stmt_);
        sqlite3_clear_bindings(stmt_);
    }
    std::int64_t integer(int col) const { return sqlite3_column_int64(stmt_, col); }
    std::string text(int col) const {
        const auto* p = sqlite3_column_text(stmt_, col);
        return p == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(p));
    }
    int columns() const { return sqlite3_column_count(stmt_); }

  private:
    sqlite3_stmt* stmt_ = nullptr;
    const fs::path* path_;
};

} // namespace

struct Store::Impl {
    fs::path path;
    sqlite3* db = nullptr;
    RunInfo info;
    std::vector<UnitRows> queue;
    bool in_transaction = false;

    ~Impl() {
        if (db != nullptr) {
            if (in_transaction) {
                sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
            }
            sqlite3_close(db);
        }
    }

    void exec(const std::string& sql) {
        char* error = nullptr;
        int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
        if (rc != SQLITE_OK) {
            std::string message = error != nullptr ? error : sqlite3_errstr(rc);
            sqlite3_free(error);
            const std::string why = advice(sqlite3_extended_errcode(db));
            throw StoreError(fmt::format("{}: {}{}", path.string(), message,
                                         why.empty() ? "" : " (" + why + ")"));
        }
    }
    Statement prepare(const std::string& sql) { return Statement(db, sql, path); }

    void open(int flags) {
        int rc = sqlite3_open_v2(path.c_str(), &db, flags, nullptr);
        if (rc != SQLITE_OK) {
            const std::string why = advice(rc);
            throw StoreError(fmt::format("{}: cannot open the results store: {}{}", path.string(),
                                         db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc),
                                         why.empty() ? "" : " (" + why + ")"));
        }
        sqlite3_extended_result_codes(db, 1);
        sqlite3_busy_timeout(db, 5000);
    }

    void read_info() {
        try {
            Statement version = prepare("SELECT value FROM run WHERE key = 'schema_version'");
            if (!version.step() || version.text(0) != std::to_string(kSchemaVersion)) {
                throw StoreError(
                    fmt::format("{}: unsupported results store version", path.string()));
            }
        } catch (const StoreError& e) {
            throw StoreError(
                fmt::format("{}: not a culture results store ({})", path.string(), e.what()));
        }
        Statement kind = prepare("SELECT value FROM run WHERE key = 'kind'");
        info.kind = kind.step() ? kind.text(0) : "";
        Statement params = prepare("SELECT name, value, may_differ FROM params ORDER BY position");
        while (params.step()) {
            info.params.push_back({params.text(0), params.text(1), params.integer(2) != 0});
        }
        Statement tables = prepare("SELECT name, keys, vals FROM tables ORDER BY position");
        while (tables.step()) {
            info.tables.push_back({tables.text(0), split(tables.text(1)), split(tables.text(2))});
        }
    }

    void write_rows(const UnitRows& unit, std::vector<Statement>& inserts, Statement& done) {
        for (std::size_t t = 0; t < info.tables.size(); ++t) {
            const std::size_t width = info.tables[t].width();
            const std::vector<std::int64_t>& flat =
                t < unit.rows.size() ? unit.rows[t] : std::vector<std::int64_t>{};
            if (flat.size() % width != 0) {
                throw StoreError(
                    fmt::format("table {}: a row needs {} values", info.tables[t].name, width));
            }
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
            fmt::format("{}: cannot create the output folder: {}", dir.string(), ec.message()));
    }
}

void apply_options(Store::Impl& impl, const StoreOptions& options) {
    impl.exec("PRAGMA journal_mode = WAL");
    impl.exec("PRAGMA synchronous = NORMAL");
    if (options.max_pages) {
        impl.exec(fmt::format("PRAGMA max_page_count = {}", *options.max_pages));
    }
}

} // namespace

Store Store::create(const fs::path& dir, const RunInfo& info, const StoreOptions& options) {
    for (const TableSchema& t : info.tables) {
        check_identifier(t.name);
        for (const auto* cols : {&t.keys, &t.values}) {
            for (const std::string& c : *cols) {
                check_identifier(c);
            }
        }
        if (t.keys.empty()) {
            throw StoreError(fmt::format("table {} has no key column", t.name));
        }
    }
    make_folder(dir);
    auto impl = std::make_unique<Impl>();
    impl->path = store_path(dir);
    if (fs::exists(impl->path)) {
        throw StoreError(fmt::format("{} already holds a results store: pass --resume to "
                                     "continue it, or choose another --out",
                                     dir.string()));
    }
    impl->open(SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    apply_options(*impl, options);
    impl->info = info;
    impl->exec("BEGIN");
    impl->exec("CREATE TABLE run (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
    impl->exec("CREATE TABLE params (position INTEGER PRIMARY KEY, name TEXT UNIQUE NOT NULL, "
               "value TEXT NOT NULL, may_differ INTEGER NOT NULL)");
    impl->exec("CREATE TABLE tables (position INTEGER PRIMARY KEY, name TEXT UNIQUE NOT NULL, "
               "keys TEXT NOT NULL, vals TEXT NOT NULL)");
    impl->exec("CREATE TABLE units (unit INTEGER PRIMARY KEY)");
    {
        Statement fact = impl->prepare("INSERT INTO run VALUES (?, ?)");
        for (auto [k, v] :
             {std::pair<std::string, std::string>{"schema_version", std::to_string(kSchemaVersion)},
              {"kind", info.kind}}) {
            fact.bind(1, k);
            fact.bind(2, v);
            fact.step();
            fact.reset();
        }
        Statement param = impl->prepare("INSERT INTO params VALUES (?, ?, ?, ?)");
        std::int64_t position = 0;
        for (const Param& p : info.params) {
            param.bind(1, position++);
            param.bind(2, p.name);
            param.bind(3, p.value);
            param.bind(4, p.may_differ_in_merge ? 1 : 0);
            param.step();
            param.reset();
        }
        Statement table = impl->prepare("INSERT INTO tables VALUES (?, ?, ?, ?)");
        position = 0;
        for (const TableSchema& t : info.tables) {
            table.bind(1, position++);
            table.bind(2, t.name);
            table.bind(3, join(t.keys, ","));
            table.bind(4, join(t.values, ","));
            table.step();
            table.reset();
            std::string columns, keys;
            for (const std::string& c : t.keys) {
                columns += c + " INTEGER NOT NULL, ";
                keys += (keys.empty() ? "" : ", ") + c;
            }
            for (const std::string& c : t.values) {
                columns += c + " INTEGER NOT NULL, ";
            }
            impl->exec(fmt::format("CREATE TABLE {} ({}PRIMARY KEY ({})) WITHOUT ROWID", t.name,
                                   columns, keys));
        }
    }
    impl->exec("COMMIT");
    return Store(std::move(impl));
}

Store Store::resume(const fs::path& dir, const RunInfo& info, const StoreOptions& options) {
    auto impl = std::make_unique<Impl>();
    impl->path = store_path(dir);
    if (!fs::exists(impl->path)) {
        // Nothing to resume: a fresh run.
        return create(dir, info, options);
    }
    impl->open(SQLITE_OPEN_READWRITE);
    apply_options(*impl, options);
    impl->read_info();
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
    if (stored.tables != info.tables) {
        throw StoreError(fmt::format("--resume: {} was written by another version of the study "
                                     "(its tables differ)",
                                     dir.string()));
    }
    return Store(std::move(impl));
}

Store Store::open(const fs::path& dir) {
    auto impl = std::make_unique<Impl>();
    impl->path = fs::is_directory(dir) ? store_path(dir) : dir;
    if (!fs::exists(impl->path)) {
        throw StoreError(fmt::format("{}: no results store here (run `culture study ... --out {}` "
                                     "first)",
                                     dir.string(), dir.string()));
    }
    impl->open(SQLITE_OPEN_READONLY);
    impl->read_info();
    return Store(std::move(impl));
}

const RunInfo& Store::info() const {
    return impl_->info;
}
const fs::path& Store::path() const {
    return impl_->path;
}

std::vector<std::int64_t> Store::done_units() const {
    std::vector<std::int64_t> out;
    Statement s = impl_->prepare("SELECT unit FROM units ORDER BY unit");
    while (s.step()) {
        out.push_back(s.integer(0));
    }
    return out;
}

void Store::add(UnitRows rows) {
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
    try {
        for (const UnitRows& unit : s.queue) {
            s.write_rows(unit, inserts, done);
        }
        s.exec("COMMIT");
        s.in_transaction = false;
    } catch (const StoreError&) {
        sqlite3_exec(s.db, "ROLLBACK", nullptr, nullptr, nullptr);
        s.in_transaction = false;
        s.queue.clear();
        throw;
    }
    s.queue.clear();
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
        return s.text(0);
    }
    return std::nullopt;
}

void Store::scan(const std::string& table, void (*visit)(void*, std::span<const std::int64_t>),
                 void* state) const {
    const TableSchema* schema = impl_->info.table(table);
    if (schema == nullptr) {
        throw StoreError(fmt::format("{}: no table '{}'", impl_->path.string(), table));
    }
    Statement s = impl_->prepare(
        fmt::format("SELECT * FROM {} ORDER BY {}", schema->name, join(schema->keys, ", ")));
    std::vector<std::int64_t> row(schema->width());
    while (s.step()) {
        for (std::size_t c = 0; c < row.size(); ++c) {
            row[c] = s.integer(static_cast<int>(c));
        }
        visit(state, row);
    }
}

std::vector<std::int64_t> Store::rows(const std::string& table) const {
    std::vector<std::int64_t> out;
    for_each_row(table, [&](std::span<const std::int64_t> row) {
        out.insert(out.end(), row.begin(), row.end());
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
    for (const TableSchema& t : info.tables) {
        text(t.name);
        text(join(t.keys, ","));
        text(join(t.values, ","));
        for_each_row(t.name, [&](std::span<const std::int64_t> row) {
            XXH3_64bits_update(state, row.data(), row.size_bytes());
        });
    }
    const std::uint64_t digest = XXH3_64bits_digest(state);
    XXH3_freeState(state);
    return digest;
}

std::size_t Store::merge_from(const fs::path& other_dir) {
    Store other = Store::open(other_dir);
    const RunInfo& mine = impl_->info;
    const RunInfo& theirs = other.info();
    if (mine.kind != theirs.kind) {
        throw StoreError(fmt::format("{} holds a `{}` study, not `{}`", other_dir.string(),
                                     theirs.kind, mine.kind));
    }
    std::vector<std::string> differ;
    for (const Param& p : mine.params) {
        const Param* o = theirs.param(p.name);
        if (!p.may_differ_in_merge && (o == nullptr || o->value != p.value)) {
            differ.push_back(
                fmt::format("{} ({} vs {})", p.name, p.value, o == nullptr ? "absent" : o->value));
        }
    }
    if (!differ.empty()) {
        throw StoreError(fmt::format("{}: cannot merge, parameters differ: {}", other_dir.string(),
                                     join(differ, "; ")));
    }
    if (mine.tables != theirs.tables) {
        throw StoreError(fmt::format("{}: cannot merge, its tables differ", other_dir.string()));
    }
    const std::vector<std::int64_t> have = done_units();
    std::size_t copied = 0;
    std::vector<UnitRows> units;
    for (std::int64_t unit : other.done_units()) {
        if (!std::binary_search(have.begin(), have.end(), unit)) {
            units.push_back({unit, std::vector<std::vector<std::int64_t>>(mine.tables.size())});
        }
    }
    // Rows come ordered by key, whose first column is the unit: bucket them per unit.
    for (std::size_t t = 0; t < mine.tables.size(); ++t) {
        other.for_each_row(mine.tables[t].name, [&](std::span<const std::int64_t> row) {
            auto it =
                std::lower_bound(units.begin(), units.end(), row[0],
                                 [](const UnitRows& u, std::int64_t v) { return u.unit < v; });
            if (it != units.end() && it->unit == row[0]) {
                it->rows[t].insert(it->rows[t].end(), row.begin(), row.end());
            }
        });
    }
    for (UnitRows& u : units) {
        add(std::move(u));
        ++copied;
    }
    commit();
    return copied;
}

} // namespace culture::results
