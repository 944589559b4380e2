#pragma once
// Positions and URIs. The compiler counts bytes (SourceRange offsets; 1-based byte columns when
// printed); LSP counts 0-based lines and UTF-16 code units within a line. LineIndex converts
// between the two over one text: a code point outside the BMP is two UTF-16 units, and a byte
// that is not valid UTF-8 counts as one unit (what an editor shows as U+FFFD).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace culture::lsp {

struct Position {
    std::uint32_t line = 0;      // 0-based
    std::uint32_t character = 0; // UTF-16 code units from the line's start
};

class LineIndex {
  public:
    explicit LineIndex(std::string_view text);
    Position position(std::uint32_t offset) const;
    // The byte offset of a position; a character past the line's end is the line's end, a line
    // past the last is the end of the text (as LSP asks of servers).
    std::uint32_t offset(Position position) const;
    std::uint32_t size() const { return static_cast<std::uint32_t>(text_.size()); }

  private:
    std::string_view text_;
    std::vector<std::uint32_t> line_starts_;
    std::uint32_t line_end(std::uint32_t line) const; // the offset of its '\n' (or text end)
};

// The length of the UTF-8 sequence starting at text[i] (1 for an invalid byte) and its
// number of UTF-16 code units.
struct Utf8Step {
    std::uint32_t bytes = 1;
    std::uint32_t units = 1;
};
Utf8Step utf8_step(std::string_view text, std::size_t i);

// file:// URIs: percent-decoding and -encoding of the path. A URI of another scheme gives an
// empty path.
std::filesystem::path path_of_uri(std::string_view uri);
std::string uri_of_path(const std::filesystem::path& path);

} // namespace culture::lsp
