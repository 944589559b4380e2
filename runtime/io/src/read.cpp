#include "culture/io/file.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

namespace culture::io {

namespace {

Error make_error(std::string_view name, std::string reason) {
    return Error{fmt::format("{}: {}", name, reason), std::move(reason)};
}

Error too_large(std::string_view name, std::size_t max_bytes) {
    return make_error(name, fmt::format("larger than the input limit of {} MiB", max_bytes >> 20));
}

// Reads until end of file, an error, or one byte past the limit (so that a file of exactly
// max_bytes is accepted and an endless one like /dev/zero is not read further).
template <class ReadChunk>
std::variant<std::string, Error> read_all(ReadChunk read_chunk, std::string_view name,
                                          std::size_t max_bytes, std::size_t size_hint) {
    std::string text;
    text.reserve(std::min(size_hint, max_bytes) + 1);
    char chunk[1 << 16];
    for (;;) {
        const std::size_t want = std::min(sizeof chunk, max_bytes + 1 - text.size());
        const long got = read_chunk(chunk, want);
        if (got < 0) {
            return make_error(name, fmt::format("read error: {}", std::strerror(errno)));
        }
        if (got == 0) {
            return text;
        }
        text.append(chunk, static_cast<std::size_t>(got));
        if (text.size() > max_bytes) {
            return too_large(name, max_bytes);
        }
    }
}

} // namespace

std::variant<std::string, Error> read_file(const std::filesystem::path& path,
                                           std::size_t max_bytes) {
    const std::string name = path.string();
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        return make_error(name, fmt::format("cannot open: {}", std::strerror(errno)));
    }
    struct stat info {};
    if (::fstat(fd, &info) != 0) {
        const int saved = errno;
        ::close(fd);
        return make_error(name, fmt::format("cannot read: {}", std::strerror(saved)));
    }
    if (S_ISDIR(info.st_mode)) {
        ::close(fd);
        return make_error(name, "is a directory, not a file");
    }
    if (S_ISREG(info.st_mode) && static_cast<std::uint64_t>(info.st_size) > max_bytes) {
        ::close(fd);
        return too_large(name, max_bytes);
    }
    auto read_chunk = [fd](char* into, std::size_t want) -> long {
        for (;;) {
            const ssize_t got = ::read(fd, into, want);
            if (got < 0 && errno == EINTR) {
                continue;
            }
            return static_cast<long>(got);
        }
    };
    auto result = read_all(read_chunk, name, max_bytes,
                           S_ISREG(info.st_mode) ? static_cast<std::size_t>(info.st_size) : 0);
    ::close(fd);
    return result;
}

std::variant<std::string, Error> read_stream(std::FILE* stream, std::string_view name,
                                             std::size_t max_bytes) {
    auto read_chunk = [stream](char* into, std::size_t want) -> long {
        const std::size_t got = std::fread(into, 1, want, stream);
        if (got == 0 && std::ferror(stream) != 0) {
            return -1;
        }
        return static_cast<long>(got);
    };
    return read_all(read_chunk, name, max_bytes, 0);
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code ec;
    return std::filesystem::equivalent(a, b, ec) && !ec;
}

} // namespace culture::io
