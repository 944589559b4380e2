// Fault injection as SQLite's own tests do it: a VFS shim ("faulty") over the default one fails
// the k-th write, sync or read (and, in the persistent mode, every one after it), for every k
// until the operation gets through untouched, around commit, merge and resume. After each fault
// the store must open (through the default VFS), hold whole units only, and resuming must reach
// the digest of the uninterrupted run.

#include "culture/results/store.h"

#include <algorithm>
#include <doctest/doctest.h>
#include <filesystem>
#include <sqlite3.h>
#include <string>
#include <unistd.h>

using namespace culture::results;
namespace fs = std::filesystem;

namespace {

enum class Op { Write, Sync, Read };

struct Faults {
    Op op = Op::Write;
    long countdown = -1; // the op fails when this reaches 0; -1: no fault armed
    bool persistent = false;
    bool fired = false;
};
Faults g_faults;

// Whether this call of `op` fails.
bool inject(Op op) {
    if (g_faults.countdown < 0 || op != g_faults.op) {
        return false;
    }
    if (g_faults.fired) {
        return g_faults.persistent;
    }
    if (g_faults.countdown-- == 0) {
        g_faults.fired = true;
        return true;
    }
    return false;
}

struct FaultFile {
    sqlite3_file base;
    sqlite3_file* real; // allocated right after this struct
};

sqlite3_file* real_of(sqlite3_file* f) {
    return reinterpret_cast<FaultFile*>(f)->real;
}

int f_close(sqlite3_file* f) {
    return real_of(f)->pMethods->xClose(real_of(f));
}
int f_read(sqlite3_file* f, void* buffer, int amount, sqlite3_int64 offset) {
    if (inject(Op::Read)) {
        return SQLITE_IOERR_READ;
    }
    return real_of(f)->pMethods->xRead(real_of(f), buffer, amount, offset);
}
int f_write(sqlite3_file* f, const void* buffer, int amount, sqlite3_int64 offset) {
    if (inject(Op::Write)) {
        return SQLITE_IOERR_WRITE;
    }
    return real_of(f)->pMethods->xWrite(real_of(f), buffer, amount, offset);
}
int f_truncate(sqlite3_file* f, sqlite3_int64 size) {
    return real_of(f)->pMethods->xTruncate(real_of(f), size);
}
int f_sync(sqlite3_file* f, int flags) {
    if (inject(Op::Sync)) {
        return SQLITE_IOERR_FSYNC;
    }
    return real_of(f)->pMethods->xSync(real_of(f), flags);
}
int f_file_size(sqlite3_file* f, sqlite3_int64* size) {
    return real_of(f)->pMethods->xFileSize(real_of(f), size);
}
int f_lock(sqlite3_file* f, int level) {
    return real_of(f)->pMethods->xLock(real_of(f), level);
}
int f_unlock(sqlite3_file* f, int level) {
    return real_of(f)->pMethods->xUnlock(real_of(f), level);
}
int f_check_reserved(sqlite3_file* f, int* out) {
    return real_of(f)->pMethods->xCheckReservedLock(real_of(f), out);
}
int f_file_control(sqlite3_file* f, int op, void* arg) {
    return real_of(f)->pMethods->xFileControl(real_of(f), op, arg);
}
int f_sector_size(sqlite3_file* f) {
    return real_of(f)->pMethods->xSectorSize(real_of(f));
}
int f_device(sqlite3_file* f) {
    return real_of(f)->pMethods->xDeviceCharacteristics(real_of(f));
}
int f_shm_map(sqlite3_file* f, int region, int size, int extend, void volatile** out) {
    return real_of(f)->pMethods->xShmMap(real_of(f), region, size, extend, out);
}
int f_shm_lock(sqlite3_file* f, int offset, int n, int flags) {
    return real_of(f)->pMethods->xShmLock(real_of(f), offset, n, flags);
}
void f_shm_barrier(sqlite3_file* f) {
    real_of(f)->pMethods->xShmBarrier(real_of(f));
}
int f_shm_unmap(sqlite3_file* f, int delete_flag) {
    return real_of(f)->pMethods->xShmUnmap(real_of(f), delete_flag);
}

const sqlite3_io_methods kMethods = {
    2, // no xFetch/xUnfetch: every read goes through xRead
    f_close,   f_read,     f_write,          f_truncate,     f_sync,        f_file_size,
    f_lock,    f_unlock,   f_check_reserved, f_file_control, f_sector_size, f_device,
    f_shm_map, f_shm_lock, f_shm_barrier,    f_shm_unmap,    nullptr,       nullptr,
};

sqlite3_vfs* g_real = nullptr;
sqlite3_vfs g_vfs;

int f_open(sqlite3_vfs*, sqlite3_filename name, sqlite3_file* file, int flags, int* out_flags) {
    auto* f = reinterpret_cast<FaultFile*>(file);
    f->real = reinterpret_cast<sqlite3_file*>(f + 1);
    const int rc = g_real->xOpen(g_real, name, f->real, flags, out_flags);
    f->base.pMethods = f->real->pMethods != nullptr ? &kMethods : nullptr;
    return rc;
}

void register_faulty_vfs() {
    if (g_real != nullptr) {
        return;
    }
    g_real = sqlite3_vfs_find(nullptr);
    g_vfs = *g_real;
    g_vfs.zName = "faulty";
    g_vfs.szOsFile = static_cast<int>(sizeof(FaultFile)) + g_real->szOsFile;
    g_vfs.xOpen = f_open;
    REQUIRE(sqlite3_vfs_register(&g_vfs, 0) == SQLITE_OK);
}

// Thousands of small stores, each synced: on a memory file system when there is one.
fs::path scratch_root() {
    std::error_code ec;
    return fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
}

struct TempDir {
    fs::path path;
    explicit TempDir(const std::string& name)
        : path(scratch_root() / ("culture_fault_" + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(path);
    }
    ~TempDir() { fs::remove_all(path); }
};

RunInfo info(const std::string& shard = "1/1") {
    RunInfo i;
    i.kind = "demo";
    i.params = {{"seed", "1", false}, {"shard", shard, true}};
    i.tables = {{"rates", {count("trial"), count("budget")}, {count("wins")}},
                {"totals", {count("trial")}, {count("n")}}};
    return i;
}

UnitRows unit(std::int64_t t) {
    static const RunInfo schema = info();
    UnitRows rows(schema, t);
    for (std::int64_t b = 0; b < 20; ++b) { // a few pages a batch
        rows.row("rates").set("trial", t).set("budget", b).set("wins", t * b);
    }
    rows.row("totals").set("trial", t).set("n", 1000 + t);
    rows.finish();
    return rows;
}

constexpr std::int64_t kUnits = 40;

// Commits units [from, to) in batches of 8.
void fill(Store& store, std::int64_t from, std::int64_t to) {
    for (std::int64_t u = from; u < to; ++u) {
        store.add(unit(u));
        if ((u + 1) % 8 == 0 || u + 1 == to) {
            store.commit();
        }
    }
}

std::uint64_t whole_digest() {
    TempDir dir("whole");
    {
        Store s = Store::create(dir.path, info());
        fill(s, 0, kUnits);
    }
    return Store::open(dir.path).content_digest();
}

// The store opens through the default VFS, its units are whole (each has its rows), and
// resuming it reaches `want`.
void check_recovers(const fs::path& dir, std::uint64_t want, const RunInfo& run) {
    const Store read = Store::open(dir);
    const std::vector<std::int64_t> done = read.done_units();
    std::size_t totals = 0;
    read.for_each_row("totals", [&](const RowView& row) {
        CHECK(row["n"] == 1000 + row["trial"]);
        ++totals;
    });
    CHECK(totals == done.size());
    CHECK(read.rows("rates").size() == done.size() * 20 * 3);
    Store resumed = Store::resume(dir, run);
    const std::vector<std::int64_t> have = resumed.done_units();
    for (std::int64_t u = 0; u < kUnits; ++u) {
        if (!std::binary_search(have.begin(), have.end(), u)) {
            resumed.add(unit(u));
        }
    }
    resumed.commit();
    CHECK(resumed.content_digest() == want);
}

struct Scenario {
    const char* name;
    // Runs the operation under the armed faults; throws StoreError when one hits.
    void (*run)(const fs::path& dir);
    // Prepares the folder before the faults are armed.
    void (*prepare)(const fs::path& dir);
};

void prepare_half(const fs::path& dir) {
    Store s = Store::create(dir, info());
    fill(s, 0, kUnits / 2);
}

void run_commit(const fs::path& dir) {
    StoreOptions faulty;
    faulty.vfs = "faulty";
    Store s = Store::resume(dir, info(), faulty);
    fill(s, kUnits / 2, kUnits);
}

void prepare_shards(const fs::path& dir) {
    Store a = Store::create(dir / "a", info("1/2"));
    fill(a, 0, kUnits / 2);
    Store b = Store::create(dir / "b", info("2/2"));
    fill(b, kUnits / 2, kUnits);
    Store out = Store::create(dir, info("merged"));
    out.merge_from(dir / "a");
}

void run_merge(const fs::path& dir) {
    StoreOptions faulty;
    faulty.vfs = "faulty";
    Store out = Store::resume(dir, info("merged"), faulty);
    const Store in = Store::open(dir / "b", faulty);
    out.merge_from(in);
    out.commit();
}

void run_create(const fs::path& dir) {
    StoreOptions faulty;
    faulty.vfs = "faulty";
    Store s = Store::create(dir, info(), faulty);
    fill(s, 0, kUnits / 2);
}

void prepare_nothing(const fs::path&) {}

} // namespace

TEST_CASE("the k-th failed write, sync or read leaves a store that opens and resumes to the "
          "uninterrupted digest") {
    register_faulty_vfs();
    const std::uint64_t want = whole_digest();
    const Scenario scenarios[] = {{"commit", run_commit, prepare_half},
                                  {"merge", run_merge, prepare_shards},
                                  {"create", run_create, prepare_nothing}};
    for (const Scenario& scenario : scenarios) {
        for (Op op : {Op::Write, Op::Sync, Op::Read}) {
            for (bool persistent : {false, true}) {
                std::size_t faults = 0;
                for (long k = 0; k < 400; ++k) {
                    CAPTURE(scenario.name);
                    CAPTURE(static_cast<int>(op));
                    CAPTURE(persistent);
                    CAPTURE(k);
                    TempDir dir(std::string(scenario.name) + "_" + std::to_string(k));
                    scenario.prepare(dir.path);
                    g_faults = {op, k, persistent, false};
                    bool failed = false;
                    try {
                        scenario.run(dir.path);
                    } catch (const StoreError&) {
                        failed = true;
                    }
                    const bool fired = g_faults.fired;
                    g_faults = {};
                    if (!fired) {
                        CHECK(!failed);
                        break; // k is past the operation's last op: every k was tried
                    }
                    faults += failed ? 1 : 0;
                    const fs::path store = dir.path / kStoreFile;
                    if (!fs::exists(store)) {
                        CHECK(std::string(scenario.name) == "create"); // no half-made store
                        continue;
                    }
                    check_recovers(dir.path, want,
                                   std::string(scenario.name) == "merge" ? info("merged") : info());
                }
                // Each operation does I/O that can fail: the loop must have met faults.
                if (op != Op::Read || std::string(scenario.name) != "create") {
                    CHECK(faults > 0);
                }
            }
        }
    }
}
