// What two stores of one study share: the content digest, and the merge of one into another.

#include "store_impl.h"

#include <algorithm>
#include <fmt/format.h>
#include <xxhash.h>

namespace culture::results {

namespace fs = std::filesystem;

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
