#pragma once
// The results store of a study: one SQLite file (results.sqlite) in the output folder, the
// "application file format" of a run. It holds
//   run      key/value facts about the run: study kind, schema version, culture hash, timings;
//   params   every parameter of the run (name, value, and whether stores that differ in it may
//            still be merged: a shard number may differ, a seed may not);
//   tables   the row tables the study declared (names of key and value columns);
//   units    the units of work (trials) whose rows are all committed;
//   <table>  one row table per declaration: integer key columns (the first is the unit) and
//            integer value columns, primary key = the key columns.
// A unit's rows and its entry in `units` are written in the same transaction, so a run killed
// at any moment leaves only whole units and `--resume` continues with the others. WAL journal:
// readers (report, export) can open the store while a run writes it.
//
// Every failure (cannot create, read-only, disk full, not a store, wrong parameters) throws
// StoreError with a message that names the file and says what to do; whatever was committed
// before stays committed.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace culture::results {

inline constexpr int kSchemaVersion = 1;
inline constexpr const char* kStoreFile = "results.sqlite";

class StoreError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct Param {
    std::string name, value;
    bool may_differ_in_merge = false; // e.g. the shard: stores of different shards merge
    friend bool operator==(const Param&, const Param&) = default;
};

// A study's row table. All columns hold 64-bit integers (rates are derived at report time).
struct TableSchema {
    std::string name;
    std::vector<std::string> keys;   // keys[0] is the unit column
    std::vector<std::string> values; // the counts
    std::size_t width() const { return keys.size() + values.size(); }
    friend bool operator==(const TableSchema&, const TableSchema&) = default;
};

struct RunInfo {
    std::string kind; // "random", "culture", "tournament", ... (what `culture report` reads)
    std::vector<Param> params;
    std::vector<TableSchema> tables;
    const Param* param(std::string_view name) const;
    const TableSchema* table(std::string_view name) const;
};

// The rows of one finished unit: rows[t] is table t's rows, flattened (width() values a row).
struct UnitRows {
    std::int64_t unit = 0;
    std::vector<std::vector<std::int64_t>> rows;
};

struct StoreOptions {
    // Test hook: a cap on the file's pages, so that "disk full" can be exercised.
    std::optional<std::int64_t> max_pages;
};

class Store {
  public:
    // A new store in `dir` (created if missing). Refuses if `dir` already holds one.
    static Store create(const std::filesystem::path& dir, const RunInfo& info,
                        const StoreOptions& options = {});
    // The store in `dir` for a resumed run: refuses unless its kind, parameters and tables
    // equal `info`'s, naming every parameter that differs.
    static Store resume(const std::filesystem::path& dir, const RunInfo& info,
                        const StoreOptions& options = {});
    // An existing store, read-only.
    static Store open(const std::filesystem::path& dir);

    Store(Store&&) noexcept;
    Store& operator=(Store&&) noexcept;
    ~Store();

    const RunInfo& info() const;
    const std::filesystem::path& path() const;

    // Units whose rows are committed, ascending.
    std::vector<std::int64_t> done_units() const;
    // Queues a unit's rows; they are written at the next commit().
    void add(UnitRows rows);
    std::size_t pending() const;
    // Writes every queued unit in one transaction. On failure nothing of the batch is kept,
    // everything before it is, and StoreError says why.
    void commit();

    // Facts about the run that are not parameters (timings, culture hash, shard done...).
    void set_fact(const std::string& key, const std::string& value);
    std::optional<std::string> fact(const std::string& key) const;

    // All rows of a table, ordered by key, flattened.
    std::vector<std::int64_t> rows(const std::string& table) const;
    // Runs `visit(row)` for each row of `table` ordered by key, without loading them all.
    template <class Visit> void for_each_row(const std::string& table, Visit&& visit) const;

    // A digest of the content (kind, parameters that must agree, tables, units and rows in key
    // order): two runs that computed the same results have the same digest, whatever their
    // thread count, shard split, interruption or timing.
    std::uint64_t content_digest() const;

    // Copies every unit of `other` that this store does not have yet. Refuses (naming them)
    // if kinds, tables or the parameters that must agree differ.
    std::size_t merge_from(const std::filesystem::path& other_dir);

    struct Impl;

  private:
    explicit Store(std::unique_ptr<Impl> impl);
    void scan(const std::string& table, void (*visit)(void*, std::span<const std::int64_t>),
              void* state) const;
    std::unique_ptr<Impl> impl_;
};

template <class Visit> void Store::for_each_row(const std::string& table, Visit&& visit) const {
    using V = std::remove_reference_t<Visit>;
    scan(
        table,
        [](void* state, std::span<const std::int64_t> row) { (*static_cast<V*>(state))(row); },
        const_cast<void*>(static_cast<const void*>(&visit)));
}

// "a, b" for error messages.
std::string join(const std::vector<std::string>& items, std::string_view separator = ", ");

} // namespace culture::results
