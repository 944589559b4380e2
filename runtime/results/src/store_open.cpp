// Opening a results store: a new one (built under a temporary name, then linked), a resumed
// one, a read-only one; the connection and the writer's lock (store.h, README.md).

#include "store_impl.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <system_error>
#include <unistd.h>

namespace culture::results {

namespace fs = std::filesystem;

using detail::check_schema;
using detail::failure;
using detail::fault_of;
using detail::file_uri;
using detail::Statement;
using detail::write_schema;

namespace {

// The byte a writer locks (an open-file-description lock, far beyond SQLite's own lock bytes
// at 1 GiB), so one process writes a store at a time and a second is refused at once.
constexpr off_t kWriterLockByte = off_t{1} << 40;

} // namespace

Store::Impl::~Impl() {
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

void Store::Impl::exec(const std::string& sql) {
    char* error = nullptr;
    int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
    if (rc != SQLITE_OK) {
        std::string message = error != nullptr ? error : sqlite3_errstr(rc);
        sqlite3_free(error);
        throw StoreError(failure(path, message, sqlite3_extended_errcode(db)),
                         fault_of(sqlite3_extended_errcode(db)));
    }
}

std::int64_t Store::Impl::pragma(const std::string& name) {
    Statement s = prepare("PRAGMA " + name);
    if (!s.step()) {
        throw StoreError(fmt::format("{}: PRAGMA {} gave nothing", path.string(), name));
    }
    return s.integer(0, "PRAGMA " + name);
}

void Store::Impl::open_uri(const std::string& uri, int flags, const StoreOptions& options) {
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
void Store::Impl::lock_for_writing() {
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

} // namespace culture::results
