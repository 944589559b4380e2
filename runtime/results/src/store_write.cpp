// Writing results: units queued with their rows checked, then committed in one transaction.

#include "store_impl.h"

#include <fmt/format.h>

namespace culture::results {

namespace fs = std::filesystem;

using detail::Statement;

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

void Store::Impl::write_rows(const UnitRows& unit, std::vector<Statement>& inserts,
                             Statement& done) {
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

} // namespace culture::results
