// Private to culture_results (not installed, not under include/): what the store's source
// files share. store.h is the interface; the store is written in one file per concern:
//   store_sqlite.cpp  the SQLite layer: what a failure means to the user, identifiers, URIs
//   store_open.cpp    create, resume and open; the connection and the writer's lock
//   store_schema.cpp  the schema written into a new store, read back and checked on open
//   store_write.cpp   units queued and committed, facts
//   store_read.cpp    parameters, facts, units and rows read back, every value checked
//   store_merge.cpp   the content digest and the merge of two stores of one study

#pragma once

#include "culture/results/store.h"

#include <filesystem>
#include <fmt/format.h>
#include <optional>
#include <set>
#include <sqlite3.h>
#include <string>
#include <vector>

namespace culture::results {

namespace detail {

// Names of tables and columns are spliced into SQL, and a store read may be anyone's file:
// identifiers only (StoreError otherwise).
bool is_identifier(const std::string& name);
void check_identifier(const std::string& name);
// The ColumnType whose column_type_name is `name`.
std::optional<ColumnType> type_of(const std::string& name);

// Whose fault an SQLite failure is (culture/base/error.h): the system's when it would not let
// the store be written (exit 2, like every "cannot write"), else the store's content (exit 1).
base::Fault fault_of(int code);
// "PATH: MESSAGE (what to do)" for an SQLite failure with (extended) result code `code`.
std::string failure(const std::filesystem::path& path, const std::string& message, int code);
// "a text value", "NULL"...: what a value of that SQLite type is, for an error.
const char* value_kind(int sqlite_type);
// A URI for sqlite3_open_v2 (SQLITE_OPEN_URI): the path percent-encoded, then `query`.
std::string file_uri(const std::filesystem::path& path, const std::string& query);

// A prepared statement whose failures throw StoreError naming the store.
class Statement {
  public:
    Statement(sqlite3* db, const std::string& sql, const std::filesystem::path& path)
        : path_(&path) {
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
    const std::filesystem::path* path_;
};

} // namespace detail

struct Store::Impl {
    std::filesystem::path path;
    sqlite3* db = nullptr;
    RunInfo info;
    std::vector<UnitRows> queue;
    std::set<std::int64_t> queued;
    bool in_transaction = false;
    bool writable = false;
    int lock_fd = -1;
    // Per table and column: the size of the list an Index column indexes.
    std::vector<std::vector<std::size_t>> list_sizes;

    // Rolls back an open transaction, leaves a written store in rollback-journal mode, closes.
    ~Impl();

    // The connection (store_open.cpp).
    void exec(const std::string& sql);
    detail::Statement prepare(const std::string& sql) { return detail::Statement(db, sql, path); }
    std::int64_t pragma(const std::string& name);
    void open_uri(const std::string& uri, int flags, const StoreOptions& options);
    void lock_for_writing();

    // The stored schema read into `info` and checked (store_schema.cpp).
    void check_identity();
    Column read_column(detail::Statement& s, const std::string& table);
    void read_info();
    void check_tables_exist();
    void resolve_lists();

    // Values read or written (store_read.cpp): within their column, else StoreError.
    [[noreturn]] void bad_value(const TableSchema& t, std::size_t c, std::int64_t unit,
                                const std::string& what) const;
    void check_value(std::size_t table, std::size_t c, std::int64_t v, std::int64_t unit) const;
    std::string select_rows(const TableSchema& t) const;

    // One unit's rows and its `units` entry, inside commit()'s transaction (store_write.cpp).
    void write_rows(const UnitRows& unit, std::vector<detail::Statement>& inserts,
                    detail::Statement& done);
};

namespace detail {

// A new store's declared tables are sound (identifiers, a key, at most 64 columns).
void check_schema(const RunInfo& info);
// The schema of a new store, written into it in one transaction.
void write_schema(Store::Impl& impl, const RunInfo& info);

} // namespace detail

} // namespace culture::results
