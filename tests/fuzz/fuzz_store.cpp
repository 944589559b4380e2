// libFuzzer target for the results store's reader: a store is a file people pass around, so
// every mutated store must be refused with a StoreError or read soundly, never crash, hang or
// throw anything else. At start the target writes a small valid store of a culture study
// (results::Store, study::study_tables); each input damages a copy of it in one of two ways
// (the first byte picks):
//   0  bytes: (offset u16, xor u8) patches over the file's image, anywhere: B-tree pages,
//      the header, the metadata tables;
//   1  values: (table u8, row u8, column u8, kind u8, payload) updates through SQL, so the
//      damage is semantic: a text, real, NULL or blob where an integer belongs, an integer out
//      of range, an index past its list, a metadata value changed.
// Then it does what report, export-results, merge and --resume do: open (identity, quick_check,
// metadata), expect_tables, the list and number parameters, every row of every table by name,
// the CSV export of each table and the content digest.

#include "culture/results/export.h"
#include "culture/results/store.h"
#include "culture/study/options.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sqlite3.h>
#include <string>
#include <unistd.h>
#include <vector>

using namespace culture;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
    static const fs::path dir = [] {
        std::error_code ec;
        const fs::path root =
            fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
        fs::path d = root / ("culture_fuzz_store_" + std::to_string(::getpid()));
        fs::remove_all(d, ec);
        fs::create_directories(d / "base");
        fs::create_directories(d / "case");
        // Removed at exit; the name outlives the static destructors (never freed).
        static const std::string* const name = new std::string(d.string());
        std::atexit([] {
            std::error_code e;
            fs::remove_all(*name, e);
        });
        return d;
    }();
    return dir;
}

// A culture study's store: 3 units, 2 strategies, budgets 0..2 and unlimited, an audit.
std::vector<char> make_base() {
    results::RunInfo info;
    info.kind = "culture";
    info.params = {{"seed", "1", false},       {"trials", "3", false},
                   {"agents", "4", false},     {"strategies", "defensive,random", false},
                   {"budgets", "0..2", false}, {"y1", "0.666667", false},
                   {"y2", "0.333333", false},  {"culture_hash", "00000000000000ab", false},
                   {"shard", "1/1", true}};
    info.tables = study::study_tables(study::Kind::Culture);
    const fs::path dir = scratch() / "base";
    {
        results::Store store = results::Store::create(dir, info);
        store.set_fact("arguments", "a\t1\t2\nb\t3\t4");
        for (std::int64_t t = 0; t < 3; ++t) {
            results::UnitRows rows(info, t);
            rows.row("trials")
                .set("trial", t)
                .set("arguments", 2)
                .set("nodes", 4)
                .set("attacks", 3)
                .set("culture_hash", 0)
                .set("pairs", 12)
                .set("gt_pro", 5 + t)
                .set("gt_arcs", 2);
            for (std::int64_t s = 0; s < 2; ++s) {
                for (std::int64_t b : {0, 1, 2, -1}) {
                    rows.row("budgets")
                        .set("trial", t)
                        .set("strategy", s)
                        .set("budget", b)
                        .set("dialogues", 12)
                        .set("conceded", 3 + b)
                        .set("wrong", 2)
                        .set("pro_wins", 6)
                        .set("c1", 1)
                        .set("c2", s)
                        .set("c3", 2)
                        .set("re_arcs", 3)
                        .set("flips", 1)
                        .set("differs_unlimited", b < 0 ? 0 : 1);
                    rows.row("audit")
                        .set("trial", t)
                        .set("strategy", s)
                        .set("budget", b)
                        .set("argument", 1)
                        .set("unaffordable", 2)
                        .set("decided", 4);
                }
                rows.row("privacy")
                    .set("trial", t)
                    .set("strategy", s)
                    .set("cost", 7)
                    .set("dialogues", 12);
            }
            store.add(std::move(rows));
        }
        store.commit();
    }
    std::ifstream in(dir / results::kStoreFile, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::vector<char>& base_image() {
    static const std::vector<char> image = make_base();
    return image;
}

void write_case(const std::vector<char>& image) {
    const fs::path file = scratch() / "case" / results::kStoreFile;
    std::error_code ec;
    for (const char* suffix : {"", "-journal", "-wal", "-shm"}) {
        fs::remove(fs::path(file.string() + suffix), ec);
    }
    std::ofstream(file, std::ios::binary)
        .write(image.data(), static_cast<std::streamsize>(image.size()));
}

// Mode 1: one SQL update of a value of the store, chosen by the input.
void damage_value(const std::uint8_t* data, std::size_t size) {
    if (size < 4) {
        return;
    }
    static const char* const kTargets[][2] = {
        {"budgets", "strategy"}, {"budgets", "budget"}, {"budgets", "conceded"},
        {"budgets", "trial"},    {"audit", "argument"}, {"privacy", "cost"},
        {"trials", "pairs"},     {"units", "unit"},     {"params", "value"},
        {"params", "name"},      {"tables", "name"},    {"tables", "key_columns"},
        {"columns", "type"},     {"columns", "name"},   {"columns", "min"},
        {"columns", "max"},      {"columns", "list"},   {"columns", "decimals"},
        {"columns", "special"},  {"run", "value"},      {"audit", "decided"},
    };
    constexpr std::size_t kCount = sizeof kTargets / sizeof kTargets[0];
    const char* const* target = kTargets[data[0] % kCount];
    const int row = data[1];
    const int kind = data[2] % 6;
    const std::string payload(reinterpret_cast<const char*>(data + 3), size - 3);
    const fs::path file = scratch() / "case" / results::kStoreFile;
    sqlite3* db = nullptr;
    if (sqlite3_open(file.c_str(), &db) != SQLITE_OK) {
        sqlite3_close(db);
        return;
    }
    // The row-th row by key (WITHOUT ROWID tables) or by rowid.
    const std::string table = target[0];
    const std::string key = table == "budgets"   ? "trial, strategy, budget"
                            : table == "audit"   ? "trial, strategy, budget, argument"
                            : table == "privacy" ? "trial, strategy, cost"
                            : table == "trials"  ? "trial"
                            : table == "columns" ? "tbl, position"
                                                 : "rowid";
    const std::string sql = "UPDATE " + table + " SET " + target[1] + " = ? WHERE (" + key +
                            ") IN (SELECT " + key + " FROM " + table + " LIMIT 1 OFFSET " +
                            std::to_string(row) + ")";
    sqlite3_stmt* stmt = nullptr;
    sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr);
    if (stmt != nullptr) {
        std::int64_t number = 0;
        for (std::size_t i = 0; i < payload.size() && i < 8; ++i) {
            number = static_cast<std::int64_t>((static_cast<std::uint64_t>(number) << 8) |
                                               static_cast<unsigned char>(payload[i]));
        }
        switch (kind) {
        case 0:
            sqlite3_bind_int64(stmt, 1, number);
            break;
        case 1:
            sqlite3_bind_int64(stmt, 1, static_cast<std::int8_t>(number));
            break;
        case 2:
            sqlite3_bind_text(stmt, 1, payload.c_str(), static_cast<int>(payload.size()),
                              SQLITE_TRANSIENT);
            break;
        case 3:
            sqlite3_bind_double(stmt, 1, static_cast<double>(number) / 7.0);
            break;
        case 4:
            sqlite3_bind_null(stmt, 1);
            break;
        default:
            sqlite3_bind_blob(stmt, 1, payload.data(), static_cast<int>(payload.size()),
                              SQLITE_TRANSIENT);
            break;
        }
        sqlite3_step(stmt);
        sqlite3_finalize(stmt);
    }
    sqlite3_close(db);
}

// What the readers do with a store.
void read_like_the_commands() {
    const results::Store store = results::Store::open(scratch() / "case");
    (void)store.content_digest();
    (void)store.done_units();
    (void)store.fact("arguments");
    for (const results::TableSchema& t : store.info().tables) {
        (void)results::table_csv(store, t.name);
    }
    store.expect_tables(study::study_tables(study::Kind::Culture));
    const std::vector<std::string> strategies = store.require_list("strategies");
    (void)store.require_number("y1");
    (void)store.require_number("y2");
    std::int64_t sum = 0;
    store.for_each_row("budgets", [&](const results::RowView& r) {
        // What the report does with an index: it must be in range.
        if (static_cast<std::size_t>(r["strategy"]) >= strategies.size()) {
            std::abort();
        }
        sum += r["dialogues"] + r["conceded"];
    });
    store.for_each_row("audit", [&](const results::RowView& r) { sum += r["decided"]; });
    (void)sum;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) {
        return 0;
    }
    std::vector<char> image = base_image();
    const std::uint8_t mode = data[0] % 2;
    if (mode == 0) {
        for (std::size_t i = 1; i + 3 <= size; i += 3) {
            const std::size_t at =
                (static_cast<std::size_t>(data[i]) << 8 | data[i + 1]) % image.size();
            image[at] = static_cast<char>(image[at] ^ static_cast<char>(data[i + 2]));
        }
        write_case(image);
    } else {
        write_case(image);
        damage_value(data + 1, size - 1);
    }
    try {
        read_like_the_commands();
    } catch (const results::StoreError&) {
        // Refused with a message: what a damaged store must get.
    }
    return 0;
}
