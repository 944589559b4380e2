// The SQLite layer of the results store (store_impl.h): what an SQLite failure means to the
// user, the names a store may hold, and the URI a store is opened by.

#include "store_impl.h"

#include <algorithm>
#include <fmt/format.h>

namespace culture::results {

namespace fs = std::filesystem;

namespace detail {

bool is_identifier(const std::string& name) {
    return !name.empty() && name.size() <= 64 &&
           !std::isdigit(static_cast<unsigned char>(name[0])) &&
           std::all_of(name.begin(), name.end(), [](char c) {
               return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
           });
}

void check_identifier(const std::string& name) {
    if (!is_identifier(name)) {
        throw StoreError(fmt::format("'{}' is not a valid table or column name", name));
    }
}

std::optional<ColumnType> type_of(const std::string& name) {
    for (ColumnType t :
         {ColumnType::Integer, ColumnType::Fixed, ColumnType::Index, ColumnType::Hash}) {
        if (name == column_type_name(t)) {
            return t;
        }
    }
    return std::nullopt;
}

base::Fault fault_of(int code) {
    switch (code & 0xFF) {
    case SQLITE_FULL:
    case SQLITE_READONLY:
    case SQLITE_CANTOPEN:
    case SQLITE_IOERR:
        return base::Fault::Io;
    default:
        return base::Fault::Input;
    }
}

namespace {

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
        return "the file is not a results store";
    case SQLITE_CORRUPT:
        return "the store is damaged";
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
        return "another process is writing this store";
    default:
        return "";
    }
}

} // namespace

std::string failure(const fs::path& path, const std::string& message, int code) {
    const std::string why = advice(code);
    return fmt::format("{}: {}{}", path.string(), message, why.empty() ? "" : " (" + why + ")");
}

const char* value_kind(int sqlite_type) {
    switch (sqlite_type) {
    case SQLITE_TEXT:
        return "a text value";
    case SQLITE_FLOAT:
        return "a real number";
    case SQLITE_BLOB:
        return "a blob";
    case SQLITE_NULL:
        return "NULL";
    default:
        return "an integer";
    }
}

std::string file_uri(const fs::path& path, const std::string& query) {
    const std::string abs = fs::absolute(path).string();
    std::string out = "file:";
    for (char c : abs) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~') {
            out += c;
        } else {
            out += fmt::format("%{:02X}", u);
        }
    }
    return out + (query.empty() ? "" : "?" + query);
}

} // namespace detail

const char* column_type_name(ColumnType type) {
    switch (type) {
    case ColumnType::Integer:
        return "integer";
    case ColumnType::Fixed:
        return "fixed";
    case ColumnType::Index:
        return "index";
    case ColumnType::Hash:
        return "hash";
    }
    return "?";
}

} // namespace culture::results
