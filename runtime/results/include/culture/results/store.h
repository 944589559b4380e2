#pragma once
// The results store of a study: one SQLite file (results.sqlite) in the output folder, the
// "application file format" of a run (README.md beside this folder: layout and checks). It holds
//   run      key/value facts about the run: study kind, culture, timings;
//   params   every parameter of the run (name, value, and whether stores that differ in it may
//            still be merged: a shard number may differ, a seed may not);
//   tables   the row tables the study declared, in order, with their number of key columns;
//   columns  every column of those tables and what its integer means (a count, a fixed-point
//            quantity with its SI unit, an index into a list parameter, ...);
//   units    the units of work (trials) whose rows are all committed;
//   <table>  one row table per declaration: 64-bit integer columns, primary key = the key
//            columns (the first is the unit).
// `PRAGMA application_id` (kApplicationId) and `PRAGMA user_version` (kFormatVersion) identify
// the file; every open checks them, the integrity of the file (PRAGMA quick_check) and that the
// tables are the declared ones, and every row read is checked against its columns' meanings, so
// an old, foreign or damaged store is refused with a StoreError naming what is wrong.
//
// A unit's rows and its entry in `units` are written in the same transaction, so a run killed
// at any moment leaves only whole units and `--resume` continues with the others. WAL journal
// while a run writes (readers can open the store meanwhile); a finished run leaves the store in
// rollback-journal mode, so readers open it read-only and create no file beside it.
//
// Every failure (cannot create, read-only, disk full, not a store, wrong parameters) throws
// StoreError with a message that names the file and says what to do; whatever was committed
// before stays committed.

#include "culture/base/error.h"

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace culture::results {

// "CuLt": what `PRAGMA application_id` of every culture results store holds.
inline constexpr std::int32_t kApplicationId = 0x43754C74;
// `PRAGMA user_version`: 2 = self-describing columns (1 had no application id, no column
// meanings and recorded the version in `run`).
inline constexpr std::int32_t kFormatVersion = 2;
inline constexpr const char* kStoreFile = "results.sqlite";

// A bad, foreign or mismatched store is bad input (exit 1); a store the system would not let us
// write (cannot create, read-only, disk full) is an I/O fault (exit 2): culture/base/error.h.
class StoreError : public base::Error {
  public:
    explicit StoreError(const std::string& message, base::Fault fault = base::Fault::Input)
        : base::Error(fault, message) {}
};

struct Param {
    std::string name, value;
    bool may_differ_in_merge = false; // e.g. the shard: stores of different shards merge
    friend bool operator==(const Param&, const Param&) = default;
};

// What a column's 64-bit integer means: how readers check it and how export-results writes it.
enum class ColumnType : std::uint8_t {
    Integer, // a number (a count, a budget, a position) in [min, max]
    Fixed,   // a quantity: value = stored / 10^decimals, in `unit` (SI)
    Index,   // an index into the comma-separated list of parameter `list` (e.g. strategies)
    Hash,    // an identity (any 64-bit value), exported in hexadecimal
};

struct Column {
    std::string name;
    ColumnType type = ColumnType::Integer;
    std::int64_t min = 0, max = std::numeric_limits<std::int64_t>::max(); // Integer, Fixed
    int decimals = 0;                                                     // Fixed
    std::string unit; // Fixed: the SI unit of the value ("m", "s", "rad", "m/s"...)
    std::string list; // Index: the parameter that holds the names
    // A value outside [min, max] with a meaning of its own (budget -1 = "unlimited").
    std::optional<std::int64_t> special;
    std::string special_label;
    friend bool operator==(const Column&, const Column&) = default;
};

// "integer", "fixed", "index", "hash": how the store's `columns` table names a type.
const char* column_type_name(ColumnType type);

// The largest count (2^40, about 10^12: a study's counts per unit stay far below), and the
// largest sum of a column over a store's rows that readers accept (2^62): a reader may add up a
// column, or two, without overflow.
inline constexpr std::int64_t kMaxCount = std::int64_t{1} << 40;
inline constexpr std::int64_t kMaxColumnSum = std::int64_t{1} << 62;

// Column declarations.
Column count(std::string name); // an integer in 0..kMaxCount
Column integer(std::string name, std::int64_t min, std::int64_t max);
Column fixed(std::string name, int decimals, std::string unit, std::int64_t min = 0);
Column index(std::string name, std::string list);
Column hash(std::string name);
Column with_special(Column column, std::int64_t value, std::string label);

// A column's position in its table, resolved once by name (TableSchema::column).
struct ColumnId {
    std::size_t position = 0;
};

// A study's row table, declared once: the writer builds its rows and every reader reads them by
// column name through it.
struct TableSchema {
    std::string name;
    std::vector<Column> keys;   // keys[0] is the unit column
    std::vector<Column> values; // the counts and quantities
    std::size_t width() const { return keys.size() + values.size(); }
    const Column& at(std::size_t position) const;
    // The column called `name`; StoreError naming the table if there is none.
    ColumnId column(std::string_view name) const;
    std::vector<std::string> key_names() const;
    std::vector<std::string> value_names() const;
    friend bool operator==(const TableSchema&, const TableSchema&) = default;
};

struct RunInfo {
    std::string kind; // "random", "culture", "tournament", ... (what `culture report` reads)
    std::vector<Param> params;
    std::vector<TableSchema> tables;
    const Param* param(std::string_view name) const;
    const TableSchema* table(std::string_view name) const;
    std::size_t table_position(std::string_view name) const; // StoreError if absent
};

// One row of a table, read from a store: values by column.
class RowView {
  public:
    RowView(const TableSchema& schema, std::span<const std::int64_t> cells)
        : schema_(&schema), cells_(cells) {}
    std::int64_t operator[](ColumnId c) const { return cells_[c.position]; }
    std::int64_t operator[](std::string_view column) const {
        return cells_[schema_->column(column).position];
    }
    std::span<const std::int64_t> cells() const { return cells_; }
    const TableSchema& schema() const { return *schema_; }

  private:
    const TableSchema* schema_;
    std::span<const std::int64_t> cells_;
};

// The rows of one finished unit, built through the run's schema by table and column name:
//   UnitRows rows(info, trial);
//   rows.row("budgets").set("trial", t).set("strategy", s)...;
// Every column of a row must be set exactly once (std::logic_error otherwise: a bug of the
// writer). rows[t] is table t's rows, flattened (what the store writes and MPI ships).
class UnitRows {
  public:
    class Row {
      public:
        Row& set(std::string_view column, std::int64_t value);

      private:
        friend class UnitRows;
        Row(UnitRows& unit, std::size_t table) : unit_(&unit), table_(table) {}
        UnitRows* unit_;
        std::size_t table_;
    };

    UnitRows() = default;
    UnitRows(const RunInfo& info, std::int64_t unit);
    // Starts a row of `table` (its cells zero until set).
    Row row(std::string_view table);
    // Checks that the last row started is complete.
    void finish();

    std::int64_t unit = 0;
    std::vector<std::vector<std::int64_t>> rows;

  private:
    const RunInfo* info_ = nullptr;
    std::size_t open_table_ = 0;
    std::uint64_t open_set_ = 0; // bit c: column c of the open row was set
    bool open_ = false;
};

struct StoreOptions {
    // Test hook: a cap on the file's pages, so that "disk full" can be exercised.
    std::optional<std::int64_t> max_pages;
    // Test hook: the name of a registered sqlite3_vfs to open the store through (fault
    // injection); empty for the default.
    std::string vfs;
};

class Store {
  public:
    // A new store in `dir` (created if missing). Refuses if `dir` already holds one. The store
    // is built beside its final name and appears only once its tables exist, so a failure at
    // creation (a full disk) leaves no store.
    static Store create(const std::filesystem::path& dir, const RunInfo& info,
                        const StoreOptions& options = {});
    // The store in `dir` for a resumed run: refuses unless its kind, parameters and tables
    // equal `info`'s, naming every one that differs.
    static Store resume(const std::filesystem::path& dir, const RunInfo& info,
                        const StoreOptions& options = {});
    // An existing store, read-only (`dir` is the study's folder or the store file itself).
    static Store open(const std::filesystem::path& dir, const StoreOptions& options = {});

    Store(Store&&) noexcept;
    Store& operator=(Store&&) noexcept;
    ~Store();

    const RunInfo& info() const;
    const std::filesystem::path& path() const;

    // Refuses (naming the table and column) a store whose tables differ from `declared`: what a
    // report of a study kind checks before reading its rows.
    void expect_tables(const std::vector<TableSchema>& declared) const;
    // The parameter `name`; StoreError naming it if the store does not record it.
    const Param& require(std::string_view name) const;
    // A list parameter ("defensive,random"): its items; StoreError if absent or empty.
    std::vector<std::string> require_list(std::string_view name) const;
    // A numeric parameter; StoreError naming it if it is absent or not a number.
    double require_number(std::string_view name) const;

    // Units whose rows are committed, ascending.
    std::vector<std::int64_t> done_units() const;
    // Queues a unit's rows; they are written at the next commit(). Refuses rows that do not
    // match the tables (a table too many or missing, a row of another unit, a partial row).
    void add(UnitRows rows);
    std::size_t pending() const;
    // Writes every queued unit in one transaction. On failure nothing of the batch is kept,
    // everything before it is, and StoreError says why.
    void commit();

    // Facts about the run that are not parameters (timings, culture hash, shard done...).
    void set_fact(const std::string& key, const std::string& value);
    std::optional<std::string> fact(const std::string& key) const;

    // All rows of a table of the units marked done, ordered by key, flattened.
    std::vector<std::int64_t> rows(const std::string& table) const;
    // Runs `visit(const RowView&)` for each row of `table` of a unit marked done, ordered by
    // key, without loading them all. Every value is checked against its column (an integer, in
    // range, a valid index, and the column's sum over the rows within kMaxColumnSum):
    // StoreError names the table, column and unit otherwise.
    template <class Visit> void for_each_row(const std::string& table, Visit&& visit) const;

    // A digest of the content (kind, parameters that must agree, tables, units and rows in key
    // order): two runs that computed the same results have the same digest, whatever their
    // thread count, shard split, interruption or timing.
    std::uint64_t content_digest() const;

    // Copies every unit of `other` that this store does not have yet. Refuses (naming them)
    // if kinds, tables or the parameters that must agree differ.
    std::size_t merge_from(const Store& other);
    std::size_t merge_from(const std::filesystem::path& other_dir);
    // Refuses (naming them) if `other` cannot be merged into this store.
    void check_mergeable(const Store& other) const;

    struct Impl;

  private:
    explicit Store(std::unique_ptr<Impl> impl);
    void scan(const std::string& table, void (*visit)(void*, const RowView&), void* state) const;
    std::unique_ptr<Impl> impl_;
};

template <class Visit> void Store::for_each_row(const std::string& table, Visit&& visit) const {
    using V = std::remove_reference_t<Visit>;
    scan(
        table, [](void* state, const RowView& row) { (*static_cast<V*>(state))(row); },
        const_cast<void*>(static_cast<const void*>(&visit)));
}

// "a, b" for error messages.
std::string join(const std::vector<std::string>& items, std::string_view separator = ", ");
// The items of a comma-separated list ("" -> none).
std::vector<std::string> split_list(const std::string& text);

} // namespace culture::results
