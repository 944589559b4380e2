#pragma once
// Reads a file or a memory buffer one line at a time through a fixed buffer, so that input of any
// size streams. Lines longer than kMaxLine are an error, not an allocation.

#include <cstdio>
#include <string>
#include <string_view>

namespace culture::argu {

class LineReader {
  public:
    static constexpr std::size_t kMaxLine = 1 << 20;

    explicit LineReader(std::FILE* file) : file_(file) {}
    explicit LineReader(std::string_view text) : text_(text), from_memory_(true) {}

    enum class Status { Line, End, TooLong, ReadError };
    // Reads the next line (without its '\n' or "\r\n") into `line`.
    Status next(std::string& line);
    std::uint64_t line_number() const { return line_number_; }

  private:
    bool fill();

    std::FILE* file_ = nullptr;
    std::string_view text_;
    bool from_memory_ = false;
    char buffer_[1 << 16];
    std::size_t begin_ = 0, end_ = 0;
    bool eof_ = false;
    std::uint64_t line_number_ = 0;
};

} // namespace culture::argu
