#include "transport.h"

#include <array>
#include <charconv>
#include <istream>
#include <nlohmann/json.hpp>
#include <ostream>

namespace culture::lsp {

namespace {

// Header names are case-insensitive (RFC 7230, which LSP's headers follow).
bool starts_with_nocase(std::string_view text, std::string_view prefix) {
    if (text.size() < prefix.size()) {
        return false;
    }
    for (std::size_t i = 0; i < prefix.size(); ++i) {
        const auto a = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
        if (a != prefix[i]) {
            return false;
        }
    }
    return true;
}

} // namespace

Transport::Line Transport::read_line(std::string& line) {
    line.clear();
    bool too_long = false;
    for (;;) {
        const int c = in_.get();
        if (c == std::char_traits<char>::eof()) {
            return line.empty() && !too_long ? Line::End : (too_long ? Line::TooLong : Line::Ok);
        }
        if (c == '\n') {
            break;
        }
        if (line.size() < kMaxHeaderLine) {
            line += static_cast<char>(c);
        } else {
            too_long = true; // keep reading to the newline, keep nothing
        }
    }
    if (!line.empty() && line.back() == '\r') {
        line.pop_back();
    }
    return too_long ? Line::TooLong : Line::Ok;
}

void Transport::skip_bytes(std::size_t n) {
    std::array<char, 65536> chunk{};
    while (n > 0 && in_) {
        const std::size_t step = std::min(n, chunk.size());
        in_.read(chunk.data(), static_cast<std::streamsize>(step));
        n -= static_cast<std::size_t>(in_.gcount());
    }
}

Incoming Transport::read() {
    std::string line;
    std::size_t headers = 0;
    bool have_length = false;
    bool bad = false;
    std::size_t length = 0;
    for (;;) {
        const Line got = read_line(line);
        if (got == Line::End) {
            if (headers == 0) {
                return {Incoming::Kind::End, {}};
            }
            log_ << "culture lsp: error: the input ended inside a message's headers\n";
            return {Incoming::Kind::Broken, {}};
        }
        if (got == Line::TooLong) {
            log_ << "culture lsp: error: header line longer than " << kMaxHeaderLine
                 << " bytes; message skipped\n";
            bad = true;
            ++headers;
            continue;
        }
        if (line.empty()) {
            if (headers == 0) {
                continue; // blank lines between messages are harmless
            }
            break;
        }
        if (++headers > kMaxHeaderLines) {
            if (!bad) {
                log_ << "culture lsp: error: more than " << kMaxHeaderLines
                     << " header lines; message skipped\n";
            }
            bad = true;
            continue;
        }
        // After a body shorter than its Content-Length said, the next header can follow the
        // leftover bytes on the same line: take it from where it starts.
        const std::size_t at = line.find("Content-Length:");
        const std::string_view header =
            at == std::string::npos ? std::string_view(line) : std::string_view(line).substr(at);
        if (starts_with_nocase(header, "content-length:")) {
            std::string_view value = header.substr(15);
            while (!value.empty() && (value.front() == ' ' || value.front() == '\t')) {
                value.remove_prefix(1);
            }
            while (!value.empty() && (value.back() == ' ' || value.back() == '\t')) {
                value.remove_suffix(1);
            }
            const auto [end, ec] =
                std::from_chars(value.data(), value.data() + value.size(), length);
            if (ec != std::errc() || end != value.data() + value.size() || value.empty()) {
                log_ << "culture lsp: error: bad Content-Length `" << value
                     << "`; message skipped\n";
                bad = true;
            } else {
                have_length = true;
            }
        } else if (at == std::string::npos && header.find(':') == std::string_view::npos) {
            log_ << "culture lsp: error: `" << header.substr(0, 80)
                 << "` is not a header line; skipped\n";
        }
    }
    if (!have_length) {
        if (!bad) {
            log_ << "culture lsp: error: message without a Content-Length header; skipped\n";
        }
        return {Incoming::Kind::Skipped, {}};
    }
    if (length > max_body_) {
        log_ << "culture lsp: error: message of " << length << " bytes exceeds the limit of "
             << max_body_ << " bytes (--max-message-bytes); skipped\n";
        skip_bytes(length);
        return {Incoming::Kind::Skipped, {}};
    }
    if (bad) {
        skip_bytes(length);
        return {Incoming::Kind::Skipped, {}};
    }
    std::string body(length, '\0');
    in_.read(body.data(), static_cast<std::streamsize>(length));
    if (static_cast<std::size_t>(in_.gcount()) != length) {
        log_ << "culture lsp: error: the input ended after " << in_.gcount() << " of the " << length
             << " bytes its Content-Length announced\n";
        return {Incoming::Kind::Broken, {}};
    }
    return {Incoming::Kind::Message, std::move(body)};
}

bool Transport::input_waiting() const {
    // libstdc++'s file buffers (std::cin once sync_with_stdio(false)) count what the pipe or
    // file holds beyond their own buffer; string streams count what is left.
    return in_.rdbuf()->in_avail() > 0;
}

void Transport::write(const nlohmann::json& message) {
    // Invalid UTF-8 in a document's text must not make dump() throw: replace it.
    const std::string body = message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    out_ << "Content-Length: " << body.size() << "\r\n\r\n" << body;
    out_.flush();
}

} // namespace culture::lsp
