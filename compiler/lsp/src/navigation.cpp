// textDocument/definition and textDocument/documentSymbol.
#include "culture/sema/module_path.h"
#include "language_features.h"

namespace culture::lsp {

nlohmann::json definition(const Analysis& a, Position at,
                          const std::vector<std::filesystem::path>& search_path) {
    const std::uint32_t offset = a.units[0].lines->offset(at);
    if (const Symbol* s = a.index.symbol_at(offset)) {
        return location_json(a, s->name_range);
    }
    const Reference* ref = a.index.reference_at(offset);
    if (ref == nullptr) {
        return nullptr;
    }
    if (ref->kind == RefKind::Module) {
        for (const Unit& unit : a.units) {
            if (unit.module == ref->name) {
                return location_json(a, unit.ast.header_range);
            }
        }
        const std::filesystem::path found = sema::find_module(ref->name, search_path);
        if (found.empty()) {
            return nullptr;
        }
        return {{"uri", uri_of_path(normal_path(found))},
                {"range", range_json(LineIndex(""), {0, 0, 0})}};
    }
    if (const Symbol* target = a.index.resolve(*ref)) {
        return location_json(a, target->name_range);
    }
    return nullptr; // a builtin or an unknown name
}

namespace {

// LSP's SymbolKind numbers.
enum LspKind : int {
    kModule = 2,
    kNamespace = 3,
    kClass = 5,
    kProperty = 7,
    kField = 8,
    kEnum = 10,
    kInterface = 11,
    kFunction = 12,
    kBoolean = 17,
    kObject = 19,
    kEnumMember = 22,
    kStruct = 23,
    kEvent = 24,
    kTypeParameter = 26,
};

// LSP forbids empty names: a declaration the parser could not name shows as "?".
const std::string kUnnamed = "?";

nlohmann::json entry(const Analysis& a, const std::string& name, std::string detail, int kind,
                     const SourceRange& range, const SourceRange& selection) {
    const LineIndex& lines = *a.units[0].lines;
    return {{"name", name.empty() ? kUnnamed : name},
            {"detail", std::move(detail)},
            {"kind", kind},
            {"range", range_json(lines, range)},
            {"selectionRange", range_json(lines, selection)},
            {"children", nlohmann::json::array()}};
}

void add_values(const Analysis& a, nlohmann::json& parent, const std::string& owner) {
    for (const Symbol& v : a.index.symbols) {
        if (v.kind == SymbolKind::EnumValue && v.container == owner && v.name_range.file == 0) {
            parent["children"].push_back(entry(a, v.name, "rank " + std::to_string(v.rank),
                                               kEnumMember, v.name_range, v.name_range));
        }
    }
}

void add_params(const Analysis& a, nlohmann::json& parent, const std::string& owner) {
    for (const Symbol& p : a.index.symbols) {
        if (p.kind == SymbolKind::Param && p.container == owner && p.name_range.file == 0) {
            parent["children"].push_back(entry(a, p.name, std::string(source_text(a, p.range)),
                                               kTypeParameter, p.range, p.name_range));
        }
    }
}

nlohmann::json symbol_entry(const Analysis& a, const Symbol& s) {
    switch (s.kind) {
    case SymbolKind::Culture: {
        const auto& m = *static_cast<const syntax::Module*>(s.decl);
        return entry(a, s.name, m.kind == syntax::Module::Kind::Module ? "module" : "culture",
                     kNamespace, s.range, s.name_range);
    }
    case SymbolKind::Import:
        return entry(a, s.name, "import", kModule, s.range, s.range);
    case SymbolKind::Type: {
        const auto& t = *static_cast<const syntax::TypeDecl*>(s.decl);
        nlohmann::json out = entry(a, s.name, std::string(source_text(a, t.type.range)), kEnum,
                                   s.range, s.name_range);
        add_values(a, out, s.name);
        return out;
    }
    case SymbolKind::Feature: {
        const auto& f = *static_cast<const syntax::FeatureDecl*>(s.decl);
        nlohmann::json out = entry(a, s.name, std::string(source_text(a, f.type.range)), kField,
                                   s.range, s.name_range);
        add_values(a, out, s.name);
        return out;
    }
    case SymbolKind::Motion:
    case SymbolKind::Argument: {
        const auto& arg = *static_cast<const syntax::ArgumentDecl*>(s.decl);
        return entry(a, s.name, (arg.motion ? "motion: " : "argument: ") + arg.sentence,
                     arg.motion ? kEvent : kClass, s.range, s.name_range);
    }
    case SymbolKind::Template:
    case SymbolKind::Def: {
        nlohmann::json out =
            entry(a, s.name, s.kind == SymbolKind::Def ? "def" : "template",
                  s.kind == SymbolKind::Def ? kFunction : kInterface, s.range, s.name_range);
        add_params(a, out, s.name);
        return out;
    }
    case SymbolKind::Agent: {
        const auto& agent = *static_cast<const syntax::AgentDecl*>(s.decl);
        nlohmann::json out = entry(a, s.name, agent.display_name, kObject, s.range, s.name_range);
        for (const syntax::AgentDecl::Assignment& v : agent.values) {
            const SourceRange whole{0, v.feature.range.begin,
                                    std::max(v.value.range.end, v.feature.range.end)};
            out["children"].push_back(entry(a, v.feature.text,
                                            std::string(source_text(a, v.value.range)), kProperty,
                                            whole, v.feature.range));
        }
        return out;
    }
    case SymbolKind::Population: {
        const auto& p = *static_cast<const syntax::PopulationDecl*>(s.decl);
        nlohmann::json out = entry(a, s.name, "", kStruct, s.range, s.name_range);
        for (const auto& fd : p.features) {
            out["children"].push_back(entry(
                a, fd.feature.text, std::string(source_text(a, fd.distribution.range)), kProperty,
                {0, fd.feature.range.begin,
                 std::max(fd.distribution.range.end, fd.feature.range.end)},
                fd.feature.range));
        }
        for (const syntax::ExprPtr& c : p.constraints) {
            if (c) {
                out["children"].push_back(entry(a, "require", std::string(source_text(a, c->range)),
                                                kBoolean, c->range, c->range));
            }
        }
        return out;
    }
    case SymbolKind::EnumValue:
    case SymbolKind::Param:
        break; // children of their declarations
    }
    return nullptr;
}

// SymbolInformation[] for clients without hierarchical outlines: the tree, flattened.
void flatten(const nlohmann::json& symbol, const std::string& uri, const std::string& container,
             nlohmann::json& out) {
    nlohmann::json info = {{"name", symbol["name"]},
                           {"kind", symbol["kind"]},
                           {"location", {{"uri", uri}, {"range", symbol["range"]}}}};
    if (!container.empty()) {
        info["containerName"] = container;
    }
    out.push_back(std::move(info));
    for (const nlohmann::json& child : symbol["children"]) {
        flatten(child, uri, symbol["name"].get<std::string>(), out);
    }
}

} // namespace

nlohmann::json document_symbols(const Analysis& a, bool hierarchical) {
    std::vector<const Symbol*> in_document;
    for (const Symbol& s : a.index.symbols) {
        if (s.name_range.file == 0) {
            in_document.push_back(&s);
        }
    }
    // The outline follows the file.
    std::stable_sort(in_document.begin(), in_document.end(), [](const Symbol* x, const Symbol* y) {
        return x->range.begin < y->range.begin;
    });
    nlohmann::json tree = nlohmann::json::array();
    for (const Symbol* s : in_document) {
        nlohmann::json e = symbol_entry(a, *s);
        if (!e.is_null()) {
            tree.push_back(std::move(e));
        }
    }
    if (hierarchical) {
        return tree;
    }
    nlohmann::json flat = nlohmann::json::array();
    for (const nlohmann::json& symbol : tree) {
        flatten(symbol, a.units[0].uri, "", flat);
    }
    return flat;
}

} // namespace culture::lsp
