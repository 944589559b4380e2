#include "culture/results/export.h"
#include "culture/results/store.h"

#include <doctest/doctest.h>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <unistd.h>

using namespace culture::results;
namespace fs = std::filesystem;

namespace {

struct TempDir {
    fs::path path;
    explicit TempDir(const std::string& name)
        : path(fs::temp_directory_path() /
               ("culture_results_" + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(path);
    }
    ~TempDir() { fs::remove_all(path); }
};

RunInfo info(const std::string& seed = "1", const std::string& shard = "1/1") {
    RunInfo i;
    i.kind = "demo";
    i.params = {{"seed", seed, false}, {"trials", "4", false}, {"shard", shard, true}};
    i.tables = {{"rates", {count("trial"), count("budget")}, {count("wins"), count("losses")}},
                {"totals", {count("trial")}, {count("n")}}};
    return i;
}

// Rows built by column name through the schema.
UnitRows unit(std::int64_t t) {
    static const RunInfo schema = info();
    UnitRows rows(schema, t);
    for (std::int64_t b = 0; b < 2; ++b) {
        rows.row("rates")
            .set("trial", t)
            .set("budget", b)
            .set("wins", 10 * t + b)
            .set("losses", 1 + b);
    }
    rows.row("totals").set("n", 100 + t).set("trial", t);
    rows.finish();
    return rows;
}

} // namespace

TEST_CASE("units are committed with their rows and listed for resume") {
    TempDir dir("basic");
    {
        Store s = Store::create(dir.path, info());
        s.add(unit(2));
        s.add(unit(0));
        CHECK(s.pending() == 2);
        s.commit();
        CHECK(s.pending() == 0);
        CHECK(s.done_units() == std::vector<std::int64_t>{0, 2});
        s.add(unit(3)); // never committed: lost with the process
    }
    Store again = Store::resume(dir.path, info());
    CHECK(again.done_units() == std::vector<std::int64_t>{0, 2});
    CHECK(again.rows("totals") == std::vector<std::int64_t>{0, 100, 2, 102});
    const Store read = Store::open(dir.path);
    CHECK(read.info().kind == "demo");
    CHECK(read.info().params.size() == 3);
    CHECK(read.info().tables == info().tables);
}

TEST_CASE("create refuses an existing store; resume refuses other parameters, naming them") {
    TempDir dir("refuse");
    { Store::create(dir.path, info()); }
    CHECK_THROWS_WITH_AS(Store::create(dir.path, info()),
                         doctest::Contains("already holds a results store"), StoreError);
    RunInfo other = info("7", "2/3");
    try {
        Store::resume(dir.path, other);
        FAIL("resume accepted other parameters");
    } catch (const StoreError& e) {
        const std::string m = e.what();
        CHECK(m.find("seed (stored 1, now 7)") != std::string::npos);
        CHECK(m.find("shard (stored 1/1, now 2/3)") != std::string::npos);
        CHECK(m.find("trials") == std::string::npos);
    }
    RunInfo kind = info();
    kind.kind = "other";
    CHECK_THROWS_AS(Store::resume(dir.path, kind), StoreError);
    CHECK_THROWS_WITH_AS(Store::open(dir.path / "nothing"), doctest::Contains("no results store"),
                         StoreError);
}

TEST_CASE("a file that is not a store is refused") {
    TempDir dir("garbage");
    fs::create_directories(dir.path);
    std::ofstream(dir.path / kStoreFile) << "not sqlite at all, just some text";
    CHECK_THROWS_WITH_AS(Store::open(dir.path), doctest::Contains("not a culture results store"),
                         StoreError);
}

TEST_CASE("the digest ignores order, shard and batching; merge unites shards") {
    TempDir a("a"), b("b"), whole("whole"), merged("merged");
    {
        Store s = Store::create(a.path, info("1", "1/2"));
        s.add(unit(1));
        s.add(unit(0));
        s.commit();
    }
    {
        Store s = Store::create(b.path, info("1", "2/2"));
        s.add(unit(3));
        s.commit();
        s.add(unit(2));
        s.commit();
    }
    {
        Store s = Store::create(whole.path, info());
        for (int t = 0; t < 4; ++t) {
            s.add(unit(t));
        }
        s.commit();
    }
    {
        Store m = Store::create(merged.path, info("1", "merged"));
        CHECK(m.merge_from(a.path) == 2);
        CHECK(m.merge_from(b.path) == 2);
        CHECK(m.merge_from(b.path) == 0); // already there
    }
    CHECK(Store::open(merged.path).content_digest() == Store::open(whole.path).content_digest());
    CHECK(Store::open(a.path).content_digest() != Store::open(whole.path).content_digest());

    TempDir c("c");
    { Store::create(c.path, info("9")); }
    Store m = Store::resume(merged.path, info("1", "merged"));
    CHECK_THROWS_WITH_AS(m.merge_from(c.path), doctest::Contains("seed (1 vs 9)"), StoreError);
}

TEST_CASE("a full disk stops the batch with a clear error and keeps what was committed") {
    TempDir dir("full");
    StoreOptions tiny;
    tiny.max_pages = 12;
    Store s = Store::create(dir.path, info(), tiny);
    s.add(unit(0));
    s.commit();
    bool failed = false;
    for (std::int64_t t = 1; t < 5000 && !failed; t += 200) {
        for (std::int64_t k = t; k < t + 200; ++k) {
            s.add(unit(k));
        }
        try {
            s.commit();
        } catch (const StoreError& e) {
            failed = true;
            CHECK(std::string(e.what()).find("disk is full") != std::string::npos);
        }
    }
    REQUIRE(failed);
    const std::vector<std::int64_t> kept = Store::open(dir.path).done_units();
    CHECK(!kept.empty());
    CHECK(kept.front() == 0);
    // Whole batches only: the count of units is 1 + a multiple of 200.
    CHECK(kept.size() % 200 == 1);
    CHECK(Store::open(dir.path).rows("totals").size() == 2 * kept.size());
}

TEST_CASE("CSV export") {
    TempDir dir("csv");
    {
        Store s = Store::create(dir.path, info());
        s.add(unit(1));
        s.commit();
    }
    const Store s = Store::open(dir.path);
    export_csv(s, "rates", dir.path / "rates.csv");
    std::ifstream in(dir.path / "rates.csv");
    std::string text, line;
    while (std::getline(in, line)) {
        text += line + "\n";
    }
    CHECK(text == "trial,budget,wins,losses\n1,0,10,1\n1,1,11,2\n");
    CHECK_THROWS_WITH_AS(export_csv(s, "nope", dir.path / "x.csv"),
                         doctest::Contains("tables: rates, totals"), StoreError);
}

TEST_CASE("rows are built by column name; a unit that does not match the schema is refused") {
    const RunInfo schema = info();
    UnitRows rows(schema, 1);
    rows.row("totals").set("trial", 1);
    CHECK_THROWS_WITH_AS(rows.finish(), doctest::Contains("leaves column n unset"),
                         std::logic_error);
    UnitRows twice(schema, 1);
    CHECK_THROWS_AS(twice.row("totals").set("n", 1).set("n", 2), std::logic_error);
    CHECK_THROWS_WITH_AS(UnitRows(schema, 1).row("nope"), doctest::Contains("no table `nope`"),
                         StoreError);
    CHECK_THROWS_WITH_AS(UnitRows(schema, 1).row("totals").set("x", 1),
                         doctest::Contains("no column `x`"), StoreError);
    TempDir dir("mismatch");
    Store s = Store::create(dir.path, info());
    UnitRows extra = unit(1);
    extra.rows.push_back({1, 2});
    CHECK_THROWS_WITH_AS(s.add(extra), doctest::Contains("rows for 3 tables, the study declares 2"),
                         StoreError);
    UnitRows other = unit(1);
    other.unit = 2;
    CHECK_THROWS_WITH_AS(s.add(other),
                         doctest::Contains("a row of unit 1 among the rows of unit 2"), StoreError);
    UnitRows negative = unit(1);
    negative.rows[1][1] = -5; // n is a count
    CHECK_THROWS_WITH_AS(s.add(negative), doctest::Contains("column `n`, unit 1: -5 is outside"),
                         StoreError);
}

TEST_CASE("a reader checks the tables against the declaration, naming the difference") {
    TempDir dir("expect");
    { Store::create(dir.path, info()); }
    const Store s = Store::open(dir.path);
    std::vector<TableSchema> declared = info().tables;
    CHECK_NOTHROW(s.expect_tables(declared));
    declared[0].values[0].name = "draws";
    CHECK_THROWS_WITH_AS(s.expect_tables(declared),
                         doctest::Contains("table `rates`: column 3 is `wins`, the study declares "
                                           "`draws`"),
                         StoreError);
    declared = info().tables;
    declared.push_back({"more", {count("trial")}, {}});
    CHECK_THROWS_WITH_AS(s.expect_tables(declared), doctest::Contains("has no table `more`"),
                         StoreError);
    CHECK_THROWS_WITH_AS(s.require("nothing"), doctest::Contains("no parameter `nothing`"),
                         StoreError);
    CHECK_THROWS_WITH_AS(s.require_number("seed") == 1 ? s.require_number("shard") : 0,
                         doctest::Contains("`shard` = '1/1' is not a number"), StoreError);
}

TEST_CASE("CSV export writes names, SI values and labels") {
    RunInfo i;
    i.kind = "demo";
    i.params = {{"strategies", "defensive,random", false}};
    i.tables = {{"boats",
                 {count("trial"), index("strategy", "strategies"),
                  with_special(integer("budget", 0, 100), -1, "unlimited")},
                 {fixed("x", 3, "m", -1000000), hash("id")}}};
    TempDir dir("si");
    {
        Store s = Store::create(dir.path, i);
        UnitRows rows(i, 0);
        rows.row("boats")
            .set("trial", 0)
            .set("strategy", 1)
            .set("budget", -1)
            .set("x", -1234)
            .set("id", 255);
        rows.row("boats")
            .set("trial", 0)
            .set("strategy", 0)
            .set("budget", 7)
            .set("x", 5)
            .set("id", -1);
        s.add(std::move(rows));
        s.commit();
    }
    CHECK(table_csv(Store::open(dir.path), "boats") ==
          "trial,strategy,budget,x (m),id\n0,defensive,7,0.005,ffffffffffffffff\n"
          "0,random,unlimited,-1.234,00000000000000ff\n");
}

TEST_CASE("a full disk at creation leaves no store, and the folder can be used again") {
    TempDir dir("full_create");
    StoreOptions tiny;
    tiny.max_pages = 3; // the schema needs more
    CHECK_THROWS_WITH_AS(Store::create(dir.path, info(), tiny),
                         doctest::Contains("cannot create the results store"), StoreError);
    CHECK(!fs::exists(dir.path / kStoreFile));
    CHECK(fs::is_empty(dir.path)); // no temporary left either
    Store again = Store::create(dir.path, info());
    again.add(unit(0));
    again.commit();
    CHECK(again.done_units() == std::vector<std::int64_t>{0});
}

TEST_CASE("one writer at a time; a finished writer leaves one file") {
    TempDir dir("lock");
    {
        Store writer = Store::create(dir.path, info());
        CHECK_THROWS_WITH_AS(Store::resume(dir.path, info()),
                             doctest::Contains("another process is writing this store"),
                             StoreError);
        const Store reader = Store::open(dir.path); // readers are welcome meanwhile
        CHECK(reader.done_units().empty());
    }
    CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator{}) == 1);
    CHECK_NOTHROW(Store::resume(dir.path, info()));
}

TEST_CASE("a column whose values add up past 2^62 is refused, so readers' sums cannot overflow") {
    RunInfo i;
    i.kind = "demo";
    i.tables = {
        {"big", {count("trial")}, {integer("v", 0, std::numeric_limits<std::int64_t>::max())}}};
    TempDir dir("sum");
    {
        Store s = Store::create(dir.path, i);
        for (std::int64_t t = 0; t < 2; ++t) {
            UnitRows rows(i, t);
            rows.row("big").set("trial", t).set("v", std::int64_t{1} << 62);
            s.add(std::move(rows));
        }
        s.commit();
    }
    CHECK_THROWS_WITH_AS(Store::open(dir.path).content_digest(),
                         doctest::Contains("column `v`, unit 0: the column's values add up to "
                                           "more than 2^62"),
                         StoreError);
}
