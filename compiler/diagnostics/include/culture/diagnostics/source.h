#pragma once
// Source files and positions. Every AST node, IR node and diagnostic carries a SourceRange: a
// file index and a byte range; lines and columns are computed only when something is printed.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace culture::diagnostics {

using FileId = std::uint32_t;

// A half-open byte range [begin, end) in one file.
struct SourceRange {
    FileId file = 0;
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
};

struct LineColumn {
    std::uint32_t line = 0;   // 1-based
    std::uint32_t column = 0; // 1-based, in bytes
};

// One loaded file: its display name, its text, and where each line starts.
class SourceFile {
  public:
    SourceFile(std::string name, std::string text);
    const std::string& name() const { return name_; }
    const std::string& text() const { return text_; }
    LineColumn line_column(std::uint32_t offset) const;
    // The text of a 1-based line, without its newline.
    std::string_view line_text(std::uint32_t line) const;
    std::uint32_t line_count() const { return static_cast<std::uint32_t>(line_starts_.size()); }

  private:
    std::string name_;
    std::string text_;
    std::vector<std::uint32_t> line_starts_;
};

// Every file a compilation read: the main file first (FileId 0), then imported modules.
class SourceManager {
  public:
    FileId add(std::string name, std::string text);
    const SourceFile& file(FileId id) const { return files_.at(id); }
    std::size_t size() const { return files_.size(); }

  private:
    std::vector<SourceFile> files_;
};

} // namespace culture::diagnostics
