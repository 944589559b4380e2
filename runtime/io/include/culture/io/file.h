#pragma once
// Files in and out, with every failure an error message rather than a silent empty read or a
// partial write.
//
// Reading is bounded: no input larger than kMaxInputBytes is read (`check /dev/zero` stops at
// the limit instead of exhausting memory), and a read error (EIO), a directory or a missing file
// is an error, never an empty text.
//
// Writing is atomic: the bytes go to a temporary file beside the target, which is flushed,
// synced, closed (each step checked) and then renamed over it; on any failure the temporary is
// removed and the target is left as it was. Targets that are not regular files (a terminal,
// /dev/full, a pipe) are written in place, still checked.

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace culture::io {

// 64 MiB: about 15 times a generated 50,000-argument culture; larger inputs are refused.
inline constexpr std::size_t kMaxInputBytes = std::size_t{64} << 20;

struct Error {
    std::string message; // "PATH: what went wrong", ready to print after "error: "
    std::string reason;  // "what went wrong" alone, for callers that name the file themselves
};

// The whole file, or an error: cannot open, is a directory, read error, larger than max_bytes.
std::variant<std::string, Error> read_file(const std::filesystem::path& path,
                                           std::size_t max_bytes = kMaxInputBytes);

// Reads all of an open stream (standard input): the same bound and errors as read_file.
std::variant<std::string, Error> read_stream(std::FILE* stream, std::string_view name,
                                             std::size_t max_bytes = kMaxInputBytes);

// Replaces `path` with `bytes` atomically (see above); nullopt on success.
std::optional<Error> write_file(const std::filesystem::path& path, std::string_view bytes);

// Writes `bytes` to an open stream and flushes it; an error if any byte was not written.
std::optional<Error> write_stream(std::FILE* stream, std::string_view name, std::string_view bytes);

// True when both paths name the same existing file (`build x.culture -o x.culture`).
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

} // namespace culture::io
