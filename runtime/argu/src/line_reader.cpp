#include "line_reader.h"

#include <cstring>

namespace culture::argu {

bool LineReader::fill() {
    if (eof_) {
        return false;
    }
    if (from_memory_) {
        eof_ = true;
        return false;
    }
    end_ = std::fread(buffer_, 1, sizeof buffer_, file_);
    begin_ = 0;
    if (end_ == 0) {
        eof_ = true;
        return false;
    }
    return true;
}

LineReader::Status LineReader::next(std::string& line) {
    line.clear();
    bool any = false;
    for (;;) {
        std::string_view chunk =
            from_memory_ ? text_ : std::string_view(buffer_ + begin_, end_ - begin_);
        if (chunk.empty()) {
            if (!fill()) {
                if (!from_memory_ && std::ferror(file_)) {
                    return Status::ReadError;
                }
                if (!any) {
                    return Status::End;
                }
                break;
            }
            continue;
        }
        any = true;
        const std::size_t newline = chunk.find('\n');
        const std::size_t take = newline == std::string_view::npos ? chunk.size() : newline;
        if (line.size() + take > kMaxLine) {
            ++line_number_;
            return Status::TooLong;
        }
        line.append(chunk.data(), take);
        const std::size_t consumed = newline == std::string_view::npos ? take : take + 1;
        if (from_memory_) {
            text_.remove_prefix(consumed);
        } else {
            begin_ += consumed;
        }
        if (newline != std::string_view::npos) {
            break;
        }
    }
    ++line_number_;
    if (!line.empty() && line.back() == '\r') {
        line.pop_back();
    }
    return Status::Line;
}

} // namespace culture::argu
