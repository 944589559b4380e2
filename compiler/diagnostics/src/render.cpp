// Rendering follows the rustc/clang layout people already read fluently:
//   seat.culture:12:5: error[E021]: unknown name `hihger`
//      12 |     fact: hihger(age)
//         |           ^^^^^^
#include "culture/base/text.h"
#include "culture/diagnostics/diagnostic.h"

#include <algorithm>
#include <fmt/format.h>

namespace culture::diagnostics {

namespace {

constexpr std::size_t kMaxShownColumns = 200; // a 10 MB line is shown cut, not whole

std::string_view severity_word(Severity s) {
    switch (s) {
    case Severity::Error:
        return "error";
    case Severity::Warning:
        return "warning";
    case Severity::Note:
        return "note";
    }
    return "error";
}

std::string_view severity_color(Severity s) {
    switch (s) {
    case Severity::Error:
        return "\x1b[1;31m";
    case Severity::Warning:
        return "\x1b[1;33m";
    case Severity::Note:
        return "\x1b[1;36m";
    }
    return "";
}

using base::printable; // one definition of what a terminal may be shown

void render_excerpt(std::string& out, const SourceFile& file, SourceRange range, bool color,
                    Severity severity) {
    const LineColumn begin = file.line_column(range.begin);
    std::string_view line = file.line_text(begin.line);
    std::size_t col = begin.column - 1;
    std::size_t shift = 0; // columns cut off the left of a very long line
    if (col > kMaxShownColumns / 2) {
        shift = col - kMaxShownColumns / 2;
    }
    line = line.substr(std::min(shift, line.size()));
    const bool cut = line.size() > kMaxShownColumns;
    line = line.substr(0, kMaxShownColumns);
    const std::string number = std::to_string(begin.line);
    const std::string gutter(number.size(), ' ');
    out += fmt::format(" {} | {}{}{}\n", number, shift ? "..." : "", printable(line),
                       cut ? "..." : "");
    // Underline to the end of the range or of the line, at least one caret.
    const std::size_t start = col - shift + (shift ? 3 : 0);
    std::size_t width = 1;
    if (range.end > range.begin) {
        const LineColumn end = file.line_column(range.end);
        width = end.line == begin.line ? end.column - begin.column
                                       : std::max<std::size_t>(1, line.size() - (col - shift));
    }
    width = std::clamp<std::size_t>(width, 1, kMaxShownColumns);
    std::string pad;
    for (std::size_t i = 0; i < start && i < line.size() + 3; ++i) {
        pad.push_back(i < line.size() && line[i] == '\t' && !shift ? '\t' : ' ');
    }
    out += fmt::format(" {} | {}{}{}{}\n", gutter, pad, color ? severity_color(severity) : "",
                       std::string(width, '^'), color ? "\x1b[0m" : "");
}

std::string location(const SourceManager& sources, SourceRange range) {
    if (range.file >= sources.size()) {
        return "<unknown>";
    }
    const SourceFile& file = sources.file(range.file);
    const LineColumn lc = file.line_column(range.begin);
    return fmt::format("{}:{}:{}", file.name(), lc.line, lc.column);
}

} // namespace

std::string render(const Diagnostic& d, const SourceManager& sources, bool color) {
    std::string out;
    const bool placed = d.has_range && d.range.file < sources.size();
    const std::string where =
        placed ? location(sources, d.range) : (sources.size() ? sources.file(0).name() : "culture");
    out += fmt::format("{}: {}{}[{}]{}: {}\n", where, color ? severity_color(d.severity) : "",
                       severity_word(d.severity), code_name(d.code), color ? "\x1b[0m" : "",
                       printable(d.message));
    if (placed) {
        render_excerpt(out, sources.file(d.range.file), d.range, color, d.severity);
    }
    for (const Note& n : d.notes) {
        if (n.has_range && n.range.file < sources.size()) {
            out += fmt::format("{}: {}note{}: {}\n", location(sources, n.range),
                               color ? severity_color(Severity::Note) : "", color ? "\x1b[0m" : "",
                               printable(n.message));
            render_excerpt(out, sources.file(n.range.file), n.range, color, Severity::Note);
        } else {
            out += fmt::format("  = note: {}\n", printable(n.message));
        }
    }
    return out;
}

std::string render_all(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
                       bool color) {
    std::string out;
    for (const Diagnostic& d : diagnostics) {
        out += render(d, sources, color);
    }
    return out;
}

} // namespace culture::diagnostics
