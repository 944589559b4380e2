#pragma once
// The one definition of "text a terminal can show": valid UTF-8 without control characters.
// The lexer rejects strings that break it, the .cbin loader and the agents reader refuse such
// names and sentences, and whatever prints user-controlled text (diagnostics, play, the REPL)
// passes it through printable() so that an ESC sequence or a stray byte cannot drive the
// terminal.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace culture::base {

// Whether the whole of `text` is a decimal integer that fits `out` (no sign for unsigned T, no
// spaces, no trailing characters); sets `out` only then. The one rule of the option readers
// that split a value themselves (--budgets LO..HI, --shard K/N).
template <class T> bool parse_whole_integer(std::string_view text, T& out) {
    T value{};
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || ptr != text.data() + text.size() || text.empty()) {
        return false;
    }
    out = value;
    return true;
}

// The length of the well-formed UTF-8 sequence starting at text[i] (1 to 4), or 0 when the
// bytes there are not one (stray continuation byte, overlong form, surrogate, past U+10FFFF,
// truncated sequence).
inline std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
    const unsigned char u = byte(0);
    if (u < 0x80) {
        return 1;
    }
    std::size_t length = 0;
    unsigned char low = 0x80; // bounds of the second byte (RFC 3629's table)
    unsigned char high = 0xbf;
    if (u >= 0xc2 && u <= 0xdf) {
        length = 2;
    } else if (u >= 0xe0 && u <= 0xef) {
        length = 3;
        low = u == 0xe0 ? 0xa0 : 0x80;
        high = u == 0xed ? 0x9f : 0xbf;
    } else if (u >= 0xf0 && u <= 0xf4) {
        length = 4;
        low = u == 0xf0 ? 0x90 : 0x80;
        high = u == 0xf4 ? 0x8f : 0xbf;
    } else {
        return 0;
    }
    if (i + length > text.size() || byte(1) < low || byte(1) > high) {
        return 0;
    }
    for (std::size_t k = 2; k < length; ++k) {
        if ((byte(k) & 0xc0) != 0x80) {
            return 0;
        }
    }
    return length;
}

// The code point of the well-formed sequence of `length` bytes at text[i].
inline std::uint32_t utf8_code_point(std::string_view text, std::size_t i, std::size_t length) {
    const auto u = static_cast<unsigned char>(text[i]);
    if (length == 1) {
        return u;
    }
    std::uint32_t cp = u & (0x7fu >> length);
    for (std::size_t k = 1; k < length; ++k) {
        cp = (cp << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3fu);
    }
    return cp;
}

// A code point that moves the cursor, switches the terminal's mode or reorders what is shown:
// C0 controls except tab (and newline when `allow_newline`), DEL, the C1 controls
// U+0080..U+009F, and the bidirectional overrides and isolates (U+202A..U+202E,
// U+2066..U+2069) that make text display differently from what it is.
inline bool is_control(std::uint32_t cp, bool allow_newline = false) {
    if (cp == '\t' || (allow_newline && cp == '\n')) {
        return false;
    }
    return cp < 0x20 || (cp >= 0x7f && cp <= 0x9f) || (cp >= 0x202a && cp <= 0x202e) ||
           (cp >= 0x2066 && cp <= 0x2069);
}

// What is wrong with `text` as displayable text, if anything.
struct TextProblem {
    std::size_t offset;  // byte offset of the first bad byte
    bool invalid_utf8;   // true: not UTF-8 here; false: a control character
    std::uint32_t value; // the byte (invalid UTF-8) or the code point (control)
};

inline std::optional<TextProblem> find_text_problem(std::string_view text,
                                                    bool allow_newline = false) {
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t length = utf8_sequence_length(text, i);
        if (length == 0) {
            return TextProblem{i, true, static_cast<unsigned char>(text[i])};
        }
        const std::uint32_t cp = utf8_code_point(text, i, length);
        if (is_control(cp, allow_newline)) {
            return TextProblem{i, false, cp};
        }
        i += length;
    }
    return std::nullopt;
}

// A one-line description of a problem, e.g. "invalid UTF-8 (byte 0xFF)" or "control character
// U+001B".
inline std::string describe(const TextProblem& p) {
    constexpr char kHex[] = "0123456789ABCDEF";
    std::string out = p.invalid_utf8 ? "invalid UTF-8 (byte 0x" : "control character U+";
    const int digits = p.invalid_utf8 ? 2 : 4;
    for (int d = digits - 1; d >= 0; --d) {
        out.push_back(kHex[(p.value >> (4 * d)) & 0xfu]);
    }
    if (p.invalid_utf8) {
        out.push_back(')');
    }
    return out;
}

// `text` with every control character and every byte of invalid UTF-8 replaced by `?`; valid
// UTF-8 (sentences, names) shows as written. Newlines are kept when `allow_newline`.
inline std::string printable(std::string_view text, bool allow_newline = false) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t length = utf8_sequence_length(text, i);
        if (length == 0 || is_control(utf8_code_point(text, i, length), allow_newline)) {
            out.push_back('?');
            i += length == 0 ? 1 : length;
            continue;
        }
        out.append(text.substr(i, length));
        i += length;
    }
    return out;
}

// How long a name, sentence or label may be where an output repeats it (the replay's
// explanations, figure titles): longer ones are clipped to this many characters, the last an
// ellipsis (clip_text), so an output grows with the number of texts it shows, not their length.
inline constexpr std::size_t kMaxShownChars = 200;

// `text` if it has at most `max_chars` characters (code points; a byte of invalid UTF-8 counts
// as one), else its first max_chars - 1 characters and "…", cut at a character boundary.
inline std::string clip_text(std::string_view text, std::size_t max_chars = kMaxShownChars) {
    std::size_t i = 0, chars = 0, cut = 0;
    while (i < text.size()) {
        if (chars + 1 == max_chars) {
            cut = i; // where the ellipsis goes, if more than one character follows
        }
        const std::size_t length = utf8_sequence_length(text, i);
        i += length == 0 ? 1 : length;
        if (++chars > max_chars) {
            return std::string(text.substr(0, cut)) + "\xe2\x80\xa6"; // U+2026
        }
    }
    return std::string(text);
}

// The escaping of user text (culture names, sentences, labels, file names) per target, each
// the one definition its writers use:
//   terminal   printable() above;
//   Markdown   markdown_text(): summary.md files;
//   <script>   script_json(): JSON embedded in an HTML page's <script> element (the replay);
//   XML        xml_text(): text and attribute values of SVG and GraphML.

// `text` as literal Markdown text inline (a table cell, a title, a list item): control
// characters and invalid UTF-8 become `?` (a newline would end the line, and the table or list
// with it), and every character that Markdown or the HTML it allows would read as syntax is
// backslash-escaped (CommonMark lets any ASCII punctuation be escaped), so `<!--`, `<script>`,
// `*`, `|` or `[x](y)` in a file name show as written.
inline std::string markdown_text(std::string_view text) {
    const std::string plain = printable(text);
    std::string out;
    out.reserve(plain.size());
    for (const char c : plain) {
        switch (c) {
        case '\\':
        case '`':
        case '*':
        case '_':
        case '{':
        case '}':
        case '[':
        case ']':
        case '(':
        case ')':
        case '<':
        case '>':
        case '#':
        case '|':
        case '!':
        case '&':
        case '~':
        case '"':
        case '\'':
            out.push_back('\\');
            break;
        default:
            break;
        }
        out.push_back(c);
    }
    return out;
}

// `text` as XML character data or a double-quoted attribute value: &, <, > and " escaped.
inline std::string xml_text(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out.push_back(c);
        }
    }
    return out;
}

// JSON text made safe to embed in an HTML <script> element: `<`, `>` and `&` are written as
// \u003c, \u003e, \u0026 (so neither `</script>` nor `<!--` followed by `<script>`, which puts
// the HTML parser in the "script data double escaped" state and swallows the rest of the page,
// can appear), and U+2028 / U+2029 as \u2028 / \u2029 (line terminators in older JavaScript).
// Outside strings JSON has none of these characters, so the result is the same JSON value.
inline std::string script_json(std::string_view json) {
    std::string out;
    out.reserve(json.size() + json.size() / 8);
    for (std::size_t i = 0; i < json.size(); ++i) {
        const char c = json[i];
        if (c == '<') {
            out += "\\u003c";
        } else if (c == '>') {
            out += "\\u003e";
        } else if (c == '&') {
            out += "\\u0026";
        } else if (c == '\xe2' && i + 2 < json.size() && json[i + 1] == '\x80' &&
                   (json[i + 2] == '\xa8' || json[i + 2] == '\xa9')) {
            out += json[i + 2] == '\xa8' ? "\\u2028" : "\\u2029";
            i += 2;
        } else {
            out.push_back(c);
        }
    }
    return out;
}

} // namespace culture::base
