#pragma once
// Readers for the ICCMA file formats, streamed line by line (a 2 GB file is read, not loaded):
//   i23  "p af N", then "i j" attack lines over 1..N, "#" comments (ICCMA 2023)
//   apx  "arg(a)." and "att(a,b)." facts (ASPARTIX)
//   tgf  argument names, a "#" line, then "a b" attack lines
// Errors are values naming the file, the line and what is wrong; nothing throws or crashes.

#include "culture/argu/framework.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace culture::argu {

enum class Format : std::uint8_t { I23, Apx, Tgf };

std::optional<Format> parse_format(std::string_view name);          // "i23", "apx", "tgf"
std::optional<Format> format_of(const std::filesystem::path& path); // by extension

struct ReadError {
    std::string file;
    std::uint64_t line = 0; // 1-based; 0 when not about one line
    std::string message;
    std::string to_string() const; // "file:line: error: message"
};

struct ReadResult {
    Framework framework;
    Format format = Format::I23;
    std::vector<std::string> names; // names[id] from apx / tgf files; empty for i23 (id + 1)
    std::optional<ReadError> error; // set on failure (framework then empty)
};

// The largest framework a reader accepts; beyond it the file is refused at the line that crosses
// the bound (for i23, the header: before anything is allocated). The bounds keep the reader's
// and the solver's memory under about 1 GB (~40 bytes per argument for the framework, the
// workspace and the output, ~40 per attack while reading: its line, the sort, the CSR arrays)
// and the read under a minute; `p af 50000000` used to allocate 1.9 GB for an empty framework.
inline constexpr std::uint64_t kMaxArguments = 2'000'000;
inline constexpr std::uint64_t kMaxAttacks = 20'000'000;
struct ReadLimits {
    std::uint64_t arguments = kMaxArguments;
    std::uint64_t attacks = kMaxAttacks;
};

ReadResult read_framework(const std::filesystem::path& path, Format format);
// Reads from memory (tests, fuzzing, with smaller limits); `file` names the source in errors.
ReadResult read_framework_text(std::string_view text, Format format, std::string file,
                               ReadLimits limits = {});

// Finds an argument by its name as the format spells it (for i23, "1".."N").
std::optional<NodeId> find_argument(const ReadResult& read, std::string_view name);
// The name of an argument as the file spells it.
std::string argument_name(const ReadResult& read, NodeId id);

} // namespace culture::argu
