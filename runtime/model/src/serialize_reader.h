// The reader of the .cbin format (serialize_format.h): bounds-checked reads that throw
// Malformed naming the byte offset, shared by the loader (serialize_read.cpp) and the checks of
// what the runtime relies on (serialize_check.cpp). Private to culture_model.

#pragma once

#include "culture/base/text.h"
#include "culture/model/culture.h"

#include <cstdint>
#include <cstring>
#include <fmt/format.h>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace culture::model::detail {

// Thrown by the reader and the checks only; deserialize() turns it into a LoadError.
struct Malformed {
    std::string message;
};

class Reader {
  public:
    explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

    std::size_t offset() const { return pos_; }
    std::size_t remaining() const { return bytes_.size() - pos_; }

    [[noreturn]] void fail_at(std::size_t at, const std::string& what) const {
        throw Malformed{fmt::format("byte {}: {}", at, what)};
    }
    [[noreturn]] void fail(const std::string& what) const { fail_at(pos_, what); }

    void need(std::size_t n, std::string_view what) const {
        if (remaining() < n) {
            fail(fmt::format("truncated {} (needs {} bytes, {} left)", what, n, remaining()));
        }
    }
    std::uint8_t u8(std::string_view what) {
        need(1, what);
        return bytes_[pos_++];
    }
    std::uint32_t u32(std::string_view what) {
        need(4, what);
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) {
            v |= static_cast<std::uint32_t>(bytes_[pos_++]) << (8 * i);
        }
        return v;
    }
    std::int32_t i32(std::string_view what) { return static_cast<std::int32_t>(u32(what)); }
    std::uint64_t u64(std::string_view what) {
        need(8, what);
        std::uint64_t lo = u32(what);
        std::uint64_t hi = u32(what);
        return lo | (hi << 32);
    }
    double f64(std::string_view what) {
        const std::uint64_t bits = u64(what);
        double v = 0;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    }
    // A list count, checked against the bytes left given the smallest size of one element, so
    // that a corrupted count can never make the loader allocate gigabytes.
    std::uint32_t count(std::string_view what, std::size_t min_element_bytes) {
        std::size_t at = pos_;
        std::uint32_t n = u32(what);
        if (min_element_bytes > 0 && n > remaining() / min_element_bytes) {
            fail_at(at, fmt::format("{} count {} exceeds the {} bytes left", what, n, remaining()));
        }
        return n;
    }
    std::string str(std::string_view what) {
        std::uint32_t n = count(what, 1);
        std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
        pos_ += n;
        return s;
    }
    // A name, sentence or label: shown on terminals and exported as JSON, so it must be what the
    // lexer lets a source hold (UTF-8 without control characters; a sentence's \n escape is a
    // newline). The checksum only catches damage, not a file crafted with a valid checksum.
    std::string text(std::string_view what) {
        const std::size_t at = pos_ + 4;
        std::string s = str(what);
        if (auto problem = base::find_text_problem(s, /*allow_newline=*/true)) {
            fail_at(at + problem->offset, fmt::format("{}: {}", what, base::describe(*problem)));
        }
        return s;
    }
    // A u8 flag and an i32 budget (written even when absent), which must not be negative.
    std::optional<std::int32_t> optional_budget(std::string_view what) {
        const std::uint8_t flag = u8(what);
        if (flag > 1) {
            fail(fmt::format("{} flag {} is not 0 or 1", what, flag));
        }
        const std::int32_t budget = i32(what);
        if (flag == 0) {
            return std::nullopt;
        }
        if (budget < 0 || budget > kMaxBudget) {
            fail_at(offset() - 4, fmt::format("{} {} is outside 0..{}", what, budget, kMaxBudget));
        }
        return budget;
    }
    SourceLocation location(std::string_view what) {
        SourceLocation l;
        l.line = u32(what);
        l.column = u32(what);
        return l;
    }
    void bytes(std::vector<std::uint8_t>& out, std::uint32_t n) {
        out.assign(bytes_.begin() + static_cast<std::ptrdiff_t>(pos_),
                   bytes_.begin() + static_cast<std::ptrdiff_t>(pos_ + n));
        pos_ += n;
    }
    // Reads an id and checks it indexes a table of `size` entries.
    std::uint32_t id(std::string_view what, std::size_t size) {
        std::size_t at = pos_;
        std::uint32_t v = u32(what);
        if (v >= size) {
            fail_at(at, fmt::format("{} {} out of range ({} entries)", what, v, size));
        }
        return v;
    }

  private:
    std::span<const std::uint8_t> bytes_;
    std::size_t pos_ = 0;
};

// What the runtime relies on beyond ids and lengths (serialize_check.cpp); each fails the
// reader at `at` (or where it stands) naming the culprit.
void check_disclosure(const Reader& r, std::size_t at, const Culture& c, const Argument& a);
void check_cost_totals(const Reader& r, const Culture& c);
void check_expansion(const Reader& r, std::size_t at, const Culture& c);

} // namespace culture::model::detail
