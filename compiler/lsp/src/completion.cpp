// textDocument/completion: names that fit where the cursor is, judged cheaply from the text
// before it on its line and from the declaration it is inside; elsewhere every name and keyword.
#include "culture/io/file.h"
#include "culture/sema/module_path.h"
#include "culture/syntax/parse.h"
#include "language_features.h"

#include <algorithm>
#include <regex>
#include <set>

namespace culture::lsp {

namespace {

// LSP's CompletionItemKind numbers.
enum ItemKind : int {
    kFunction = 3,
    kField = 5,
    kClass = 7,
    kModule = 9,
    kValue = 12,
    kKeyword = 14,
    kSnippet = 15,
    kEnumMember = 20,
    kEvent = 23,
};

// grammar/Culture.g4's reserved words and contextual ones, the feature options the AST builder
// reads (label, unit, phrase) and the accounting modes (tests/lsp/tmgrammar.py checks that
// every one of them is here).
constexpr const char* kKeywords[] = {
    "culture",    "module",     "import",  "accounting", "budget", "type",         "feature",
    "cost",       "default",    "int",     "bool",       "enum",   "motion",       "argument",
    "hypothesis", "fact",       "attacks", "except",     "below",  "template",     "def",
    "agent",      "population", "uniform", "require",    "if",     "then",         "else",
    "implies",    "or",         "and",     "not",        "in",     "true",         "false",
    "self",       "other",      "label",   "unit",       "phrase", "per_argument", "per_feature",
    "expect",     "vs",         "under",   "wins",       "by",     "convinced",    "conceded"};
constexpr const char* kBuiltins[] = {"min", "max", "abs", "lowest", "highest"};

class Items {
  public:
    // `extra`: more fields of the CompletionItem (additionalTextEdits).
    void add(std::string label, int kind, std::string detail,
             nlohmann::json extra = nlohmann::json::object()) {
        if (seen_.insert(label).second) {
            extra.update(
                {{"label", std::move(label)}, {"kind", kind}, {"detail", std::move(detail)}});
            items_.push_back(std::move(extra));
        }
    }
    nlohmann::json done() {
        std::stable_sort(items_.begin(), items_.end(),
                         [](const nlohmann::json& x, const nlohmann::json& y) {
                             return x["label"].get<std::string>() < y["label"].get<std::string>();
                         });
        return {{"isIncomplete", false}, {"items", std::move(items_)}};
    }

  private:
    std::vector<nlohmann::json> items_;
    std::set<std::string> seen_;
};

void add_kind(const Analysis& a, Items& items, SymbolKind kind) {
    for (const Symbol& s : a.index.symbols) {
        if (s.kind != kind || s.name.empty()) {
            continue;
        }
        switch (kind) {
        case SymbolKind::Feature:
            items.add(s.name, kField, "feature");
            break;
        case SymbolKind::Motion:
            items.add(s.name, kEvent, "motion");
            break;
        case SymbolKind::Argument:
            items.add(s.name, kClass, "argument");
            break;
        case SymbolKind::EnumValue:
            items.add(s.name, kEnumMember, "value of " + s.container);
            break;
        case SymbolKind::Template:
            items.add(s.name, kSnippet, "template");
            break;
        case SymbolKind::Def:
            items.add(s.name, kFunction, "helper");
            break;
        default:
            break;
        }
    }
}

void add_values(const Analysis& a, Items& items, const std::string& feature) {
    const Symbol* f = a.index.find(SymbolKind::Feature, feature);
    if (f != nullptr && static_cast<const syntax::FeatureDecl*>(f->decl)->type.kind ==
                            syntax::TypeExpr::Kind::Bool) {
        items.add("false", kValue, "bool");
        items.add("true", kValue, "bool");
        return;
    }
    for (const Symbol* v : a.index.values_of(feature)) {
        items.add(v->name, kEnumMember, "value of " + v->container);
    }
}

// The modules on the search path, as dotted names (std.compare).
void add_modules(Items& items, const std::vector<std::filesystem::path>& search_path) {
    sema::for_each_module(search_path,
                          [&](const std::string& dotted, const std::filesystem::path&) {
                              items.add(dotted, kModule, "module");
                          });
}

// The helpers and templates of the modules on the search path that the document does not
// import, each with the `import` it needs, which accepting it adds (after the last import, else
// after the header). Bounded like the compiler's hint (sema's stdlib_hint): a search path
// pointing at a large tree must not stall a completion.
void add_unimported(const Analysis& a, Items& items,
                    const std::vector<std::filesystem::path>& search_path, bool helpers) {
    constexpr std::size_t kMaxModules = 64;
    const Unit& doc = a.units[0];
    const syntax::Module& ast = doc.ast;
    const SourceRange after = ast.imports.empty() ? ast.header_range : ast.imports.back().range;
    const std::uint32_t line =
        ast.kind == syntax::Module::Kind::Missing ? 0 : doc.lines->position(after.end).line + 1;
    std::set<std::string> imported;
    for (const syntax::ImportDecl& i : ast.imports) {
        imported.insert(i.module);
    }
    std::size_t seen = 0;
    sema::for_each_module(search_path, [&](const std::string& dotted,
                                           const std::filesystem::path& p) {
        if (imported.count(dotted) != 0 || ++seen > kMaxModules) {
            return;
        }
        auto text = io::read_file(p);
        if (std::holds_alternative<io::Error>(text)) {
            return;
        }
        const diagnostics::SourceFile file(p.string(), std::get<std::string>(std::move(text)));
        diagnostics::Diagnostics ignored;
        const syntax::Module module = syntax::parse(file, 0, ignored);
        if (module.kind != syntax::Module::Kind::Module || module.name.text != dotted) {
            return;
        }
        const nlohmann::json at = {{"line", line}, {"character", 0}};
        const nlohmann::json edit = {
            {"additionalTextEdits",
             {{{"range", {{"start", at}, {"end", at}}}, {"newText", "import " + dotted + "\n"}}}}};
        for (std::size_t i = 0; helpers && i < module.defs.size(); ++i) {
            items.add(module.defs[i].name.text, kFunction,
                      "helper in " + dotted + " (adds its import)", edit);
        }
        for (const syntax::TemplateDecl& t : module.templates) {
            items.add(t.name.text, kSnippet, "template in " + dotted + " (adds its import)", edit);
        }
    });
}

template <typename Decl> bool inside(const std::vector<Decl>& decls, std::uint32_t offset) {
    return std::any_of(decls.begin(), decls.end(), [&](const Decl& d) {
        return d.range.begin < offset && offset <= d.range.end;
    });
}

} // namespace

nlohmann::json completion(const Analysis& a, Position at,
                          const std::vector<std::filesystem::path>& search_path) {
    const Unit& doc = a.units[0];
    const std::uint32_t offset = doc.lines->offset(at);
    const std::uint32_t line_start = doc.lines->offset({at.line, 0});
    const std::string& text = doc.file->text();
    // The context is local, and std::regex recurses per character: only the line's last 200
    // bytes are looked at, so a pasted megabyte line cannot exhaust the stack.
    const std::uint32_t from = offset - std::min<std::uint32_t>(offset - line_start, 200);
    std::string before = text.substr(from, offset - from);
    // The word being typed is the client's to filter; what decides is what precedes it.
    while (!before.empty() &&
           (std::isalnum(static_cast<unsigned char>(before.back())) != 0 || before.back() == '_')) {
        before.pop_back();
    }
    Items items;
    std::smatch m;
    static const std::regex member(R"((self|other)\s*\.\s*$)");
    static const std::regex import_line(R"(^\s*import\s+[A-Za-z0-9_.]*$)");
    static const std::regex attacks(R"(\b(attacks|except)\b[^{}:]*$)");
    static const std::regex template_use(R"(^\s*argument\b.*=\s*$)");
    static const std::regex assigned(
        R"(\b([A-Za-z_][A-Za-z0-9_]*)\s*(=|~\s*(uniform\s+[^.]*\.\.\s*|uniform\s+)?)\s*$)");
    static const std::regex weighted(R"(\b([A-Za-z_][A-Za-z0-9_]*)\s*~\s*\{[^}]*$)");
    if (std::regex_search(before, member)) {
        add_kind(a, items, SymbolKind::Feature);
        return items.done();
    }
    if (std::regex_search(before, import_line)) {
        add_modules(items, search_path);
        return items.done();
    }
    static const std::regex feature_default(
        R"(^\s*feature\s+([A-Za-z_][A-Za-z0-9_]*)\s*:.*\bdefault\s+$)");
    if (std::regex_search(before, m, feature_default)) {
        add_values(a, items, m[1].str());
        return items.done();
    }
    if (std::regex_search(before, template_use)) {
        add_kind(a, items, SymbolKind::Template);
        add_unimported(a, items, search_path, false);
        return items.done();
    }
    if (std::regex_search(before, attacks)) {
        add_kind(a, items, SymbolKind::Motion);
        add_kind(a, items, SymbolKind::Argument);
        items.add("below", kKeyword, "every argument declared before this one");
        items.add("except", kKeyword, "keyword");
        return items.done();
    }
    const syntax::Module& ast = doc.ast;
    const bool in_agent = inside(ast.agents, offset);
    const bool in_population = inside(ast.populations, offset);
    if (in_agent || in_population) {
        if (std::regex_search(before, m, assigned) || std::regex_search(before, m, weighted)) {
            add_values(a, items, m[1].str());
            return items.done();
        }
        if (in_agent) {
            add_kind(a, items, SymbolKind::Feature);
            return items.done();
        }
    }
    for (const SymbolKind kind : {SymbolKind::Feature, SymbolKind::Motion, SymbolKind::Argument,
                                  SymbolKind::EnumValue, SymbolKind::Template, SymbolKind::Def}) {
        add_kind(a, items, kind);
    }
    for (const char* builtin : kBuiltins) {
        items.add(builtin, kFunction, "builtin");
    }
    add_unimported(a, items, search_path, true);
    for (const char* keyword : kKeywords) {
        items.add(keyword, kKeyword, "keyword");
    }
    return items.done();
}

} // namespace culture::lsp
