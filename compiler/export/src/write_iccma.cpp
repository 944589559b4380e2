// The two argumentation-solver formats: ICCMA 2023 (numeric) and apx (named).
#include "culture/export/export.h"

#include <fmt/format.h>

namespace culture::exporter {

std::optional<Format> parse_format(std::string_view name) {
    if (name == "i23") {
        return Format::I23;
    }
    if (name == "apx") {
        return Format::Apx;
    }
    if (name == "dot") {
        return Format::Dot;
    }
    if (name == "json") {
        return Format::Json;
    }
    if (name == "tgf") {
        return Format::Tgf;
    }
    if (name == "graphml") {
        return Format::GraphML;
    }
    if (name == "node-link") {
        return Format::NodeLink;
    }
    return std::nullopt;
}

std::string write(const model::Culture& culture, Format format) {
    switch (format) {
    case Format::I23:
        return write_i23(culture);
    case Format::Apx:
        return write_apx(culture);
    case Format::Dot:
        return write_dot(culture);
    case Format::Json:
        return write_json(culture);
    case Format::Tgf:
        return write_tgf(culture);
    case Format::GraphML:
        return write_graphml(culture);
    case Format::NodeLink:
        return write_node_link(culture);
    }
    return {};
}

std::string write_i23(const model::Culture& culture) {
    std::string out;
    out.reserve(16 + culture.node_attacks.size() * 12);
    out += fmt::format("p af {}\n", culture.nodes.size());
    // Which node each id is, as comments (ICCMA 2023 allows lines starting with `#`), so that a
    // person reading the file or a solver's answer can tell `3` is Older.H.pro.
    out += fmt::format("# culture {}: node ids (canonical order)\n", culture.name);
    for (model::NodeId id = 0; id < culture.nodes.size(); ++id) {
        fmt::format_to(std::back_inserter(out), "# {} {}\n", id + 1, culture.node_name(id));
    }
    for (const model::Attack& a : culture.node_attacks) {
        fmt::format_to(std::back_inserter(out), "{} {}\n", a.attacker + 1, a.target + 1);
    }
    return out;
}

std::string apx_name(std::string_view name) {
    // An ASP constant; an upper-case start would be a variable, a `.` the end of the fact.
    bool plain = !name.empty() && name[0] >= 'a' && name[0] <= 'z';
    for (char c : name) {
        const bool ok =
            (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
        plain = plain && ok;
    }
    if (plain) {
        return std::string(name);
    }
    std::string out = "\"";
    for (char c : name) {
        if (c == '"' || c == '\\') {
            out.push_back('\\');
        }
        out.push_back(c);
    }
    return out + "\"";
}

std::string write_apx(const model::Culture& culture) {
    std::vector<std::string> names(culture.nodes.size());
    std::string out;
    for (model::NodeId id = 0; id < culture.nodes.size(); ++id) {
        names[id] = apx_name(culture.node_name(id));
        out += fmt::format("arg({}).\n", names[id]);
    }
    for (const model::Attack& a : culture.node_attacks) {
        out += fmt::format("att({},{}).\n", names[a.attacker], names[a.target]);
    }
    return out;
}

} // namespace culture::exporter
