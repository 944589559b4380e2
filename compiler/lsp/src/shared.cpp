// The helpers the features share (language_features.h).
#include "language_features.h"

namespace culture::lsp {

nlohmann::json range_json(const LineIndex& lines, const SourceRange& range) {
    const Position begin = lines.position(range.begin);
    const Position end = lines.position(std::max(range.begin, range.end));
    return {{"start", {{"line", begin.line}, {"character", begin.character}}},
            {"end", {{"line", end.line}, {"character", end.character}}}};
}

std::string_view source_text(const Analysis& analysis, const SourceRange& range) {
    if (range.file >= analysis.units.size()) {
        return {};
    }
    const std::string& text = analysis.units[range.file].file->text();
    const auto size = static_cast<std::uint32_t>(text.size());
    const std::uint32_t begin = std::min(range.begin, size);
    const std::uint32_t end = std::clamp(range.end, begin, size);
    return std::string_view(text).substr(begin, end - begin);
}

nlohmann::json location_json(const Analysis& analysis, const SourceRange& range) {
    const Unit& unit = analysis.units.at(range.file);
    return {{"uri", unit.uri}, {"range", range_json(*unit.lines, range)}};
}

} // namespace culture::lsp
