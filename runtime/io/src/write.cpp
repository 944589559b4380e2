#include "culture/io/file.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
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

Error failure(const std::filesystem::path& path, std::string_view what, int error) {
    return make_error(path.string(), fmt::format("{}: {}", what, std::strerror(error)));
}

// write(2) until every byte is out; false with errno set otherwise.
bool write_all(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t put = ::write(fd, bytes.data(), bytes.size());
        if (put < 0) {
            if (errno == EINTR) {
                continue;
            }
            return false;
        }
        if (put == 0) {
            errno = EIO;
            return false;
        }
        bytes.remove_prefix(static_cast<std::size_t>(put));
    }
    return true;
}

// A device, pipe or terminal cannot be replaced by rename: write it in place, checked.
std::optional<Error> write_in_place(const std::filesystem::path& path, std::string_view bytes) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) {
        return failure(path, "cannot open for writing", errno);
    }
    if (!write_all(fd, bytes)) {
        const int saved = errno;
        ::close(fd);
        return failure(path, "write failed", saved);
    }
    if (::close(fd) != 0) {
        return failure(path, "write failed", errno);
    }
    return std::nullopt;
}

} // namespace

std::optional<Error> write_file(const std::filesystem::path& path, std::string_view bytes) {
    if (path.empty()) {
        return Error{"the output file name is empty", "the output file name is empty"};
    }
    struct stat info {};
    if (::stat(path.c_str(), &info) == 0) {
        if (S_ISDIR(info.st_mode)) {
            return make_error(path.string(), "is a directory");
        }
        if (!S_ISREG(info.st_mode)) {
            return write_in_place(path, bytes);
        }
    }
    // The temporary lives in the target's folder, so that rename(2) is atomic (same file system).
    std::string temporary = path.string() + ".tmp.XXXXXX";
    const int fd = ::mkstemp(temporary.data());
    if (fd < 0) {
        return failure(path, "cannot create a temporary file beside it", errno);
    }
    auto abandon = [&](std::string_view what, int error) {
        ::close(fd);
        ::unlink(temporary.c_str());
        return failure(path, what, error);
    };
    // mkstemp creates 0600; give the file the permissions a plain create would (0666 & ~umask).
    const mode_t mask = ::umask(0);
    ::umask(mask);
    if (::fchmod(fd, 0666 & ~mask) != 0) {
        return abandon("cannot set permissions", errno);
    }
    if (!write_all(fd, bytes)) {
        return abandon("write failed", errno);
    }
    if (::fsync(fd) != 0) {
        return abandon("write failed (sync)", errno);
    }
    if (::close(fd) != 0) {
        const int saved = errno;
        ::unlink(temporary.c_str());
        return failure(path, "write failed (close)", saved);
    }
    if (::rename(temporary.c_str(), path.c_str()) != 0) {
        const int saved = errno;
        ::unlink(temporary.c_str());
        return failure(path, "cannot replace", saved);
    }
    return std::nullopt;
}

std::optional<Error> write_stream(std::FILE* stream, std::string_view name,
                                  std::string_view bytes) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), stream) != bytes.size() ||
        std::fflush(stream) != 0) {
        return make_error(name, fmt::format("write failed: {}", std::strerror(errno)));
    }
    return std::nullopt;
}

} // namespace culture::io
