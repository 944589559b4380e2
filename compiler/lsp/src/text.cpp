#include "text.h"

#include <algorithm>

namespace culture::lsp {

Utf8Step utf8_step(std::string_view text, std::size_t i) {
    const auto lead = static_cast<unsigned char>(text[i]);
    std::uint32_t length = 1;
    if (lead >= 0xc2 && lead <= 0xdf) {
        length = 2;
    } else if (lead >= 0xe0 && lead <= 0xef) {
        length = 3;
    } else if (lead >= 0xf0 && lead <= 0xf4) {
        length = 4;
    } else {
        return {}; // ASCII, or a byte that cannot start a sequence
    }
    if (i + length > text.size()) {
        return {};
    }
    for (std::uint32_t k = 1; k < length; ++k) {
        if ((static_cast<unsigned char>(text[i + k]) & 0xc0) != 0x80) {
            return {};
        }
    }
    return {length, length == 4 ? 2U : 1U};
}

LineIndex::LineIndex(std::string_view text) : text_(text) {
    line_starts_.push_back(0);
    for (std::uint32_t i = 0; i < text_.size(); ++i) {
        if (text_[i] == '\n') {
            line_starts_.push_back(i + 1);
        }
    }
}

std::uint32_t LineIndex::line_end(std::uint32_t line) const {
    return line + 1 < line_starts_.size() ? line_starts_[line + 1] - 1 : size();
}

Position LineIndex::position(std::uint32_t offset) const {
    offset = std::min(offset, size());
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    const auto line = static_cast<std::uint32_t>(it - line_starts_.begin() - 1);
    std::uint32_t units = 0;
    for (std::size_t i = line_starts_[line]; i < offset;) {
        const Utf8Step step = utf8_step(text_, i);
        // An offset inside a sequence (never one the compiler makes) rounds down.
        if (i + step.bytes > offset) {
            break;
        }
        units += step.units;
        i += step.bytes;
    }
    return {line, units};
}

std::uint32_t LineIndex::offset(Position position) const {
    if (position.line >= line_starts_.size()) {
        return size();
    }
    const std::uint32_t end = line_end(position.line);
    std::uint32_t i = line_starts_[position.line];
    std::uint32_t units = 0;
    while (i < end && units < position.character) {
        const Utf8Step step = utf8_step(text_, i);
        if (units + step.units > position.character) {
            break; // inside a surrogate pair: the start of the code point
        }
        units += step.units;
        i += step.bytes;
    }
    return i;
}

namespace {

int hex_value(char c) {
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

} // namespace

std::filesystem::path path_of_uri(std::string_view uri) {
    constexpr std::string_view scheme = "file://";
    if (uri.substr(0, scheme.size()) != scheme) {
        return {};
    }
    uri.remove_prefix(scheme.size());
    // file://host/path: only the local host (empty or "localhost") is a path here.
    const std::size_t slash = uri.find('/');
    if (slash == std::string_view::npos) {
        return {};
    }
    if (const std::string_view host = uri.substr(0, slash); !host.empty() && host != "localhost") {
        return {};
    }
    uri.remove_prefix(slash);
    std::string path;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size()) {
            const int hi = hex_value(uri[i + 1]);
            const int lo = hex_value(uri[i + 2]);
            if (hi >= 0 && lo >= 0) {
                path += static_cast<char>(hi * 16 + lo);
                i += 2;
                continue;
            }
        }
        path += uri[i];
    }
    return path;
}

std::string uri_of_path(const std::filesystem::path& path) {
    std::string uri = "file://";
    static constexpr char kHex[] = "0123456789ABCDEF";
    for (const char c : path.generic_string()) {
        const auto byte = static_cast<unsigned char>(c);
        const bool plain = (byte >= 'a' && byte <= 'z') || (byte >= 'A' && byte <= 'Z') ||
                           (byte >= '0' && byte <= '9') || c == '/' || c == '-' || c == '_' ||
                           c == '.' || c == '~';
        if (plain) {
            uri += c;
        } else {
            uri += '%';
            uri += kHex[byte >> 4];
            uri += kHex[byte & 15];
        }
    }
    return uri;
}

} // namespace culture::lsp
