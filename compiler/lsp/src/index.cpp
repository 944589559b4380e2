#include "index.h"

namespace culture::lsp {

namespace {

bool contains(const SourceRange& r, std::uint32_t offset) {
    // An identifier's end counts: the cursor after its last letter is still on it.
    return r.file == 0 && r.begin <= offset && offset <= r.end && r.end > r.begin;
}

} // namespace

void Index::add_type(const syntax::TypeExpr& t, const std::string& owner, diagnostics::FileId unit,
                     const SourceRange& range) {
    if (t.kind == syntax::TypeExpr::Kind::Enum) {
        std::int32_t rank = 0;
        for (const syntax::Ident& v : t.values) {
            symbols.push_back({SymbolKind::EnumValue, v.text, v.range, range, owner, rank++, &v});
        }
    } else if (t.kind == syntax::TypeExpr::Kind::Named && unit == 0) {
        references.push_back({RefKind::Type, t.name.text, t.name.range, {}, {}});
    }
}

void Index::add_params(const std::vector<syntax::Param>& params, const std::string& owner,
                       diagnostics::FileId unit, bool add_references) {
    for (const syntax::Param& p : params) {
        symbols.push_back({SymbolKind::Param, p.name.text, p.name.range, p.range, owner, 0, &p});
        if (add_references && p.kind == syntax::Param::Kind::Named) {
            references.push_back({RefKind::Type, p.type_name.text, p.type_name.range, {}, {}});
        }
    }
    (void)unit;
}

void Index::add_expr(const syntax::Expr& e, const std::string& scope) {
    using syntax::ExprKind;
    switch (e.kind) {
    case ExprKind::Name:
        references.push_back({RefKind::Name, e.name.text, e.name.range, scope, {}});
        break;
    case ExprKind::SelfFeature:
    case ExprKind::OtherFeature:
        references.push_back({RefKind::Feature, e.name.text, e.name.range, scope, {}});
        break;
    case ExprKind::Call:
        references.push_back({RefKind::Helper, e.name.text, e.name.range, scope, {}});
        break;
    default:
        break;
    }
    for (const syntax::ExprPtr& operand : e.operands) {
        if (operand) {
            add_expr(*operand, scope);
        }
    }
}

void Index::add_literal(const syntax::Literal& l, const std::string& feature) {
    if (l.kind == syntax::Literal::Kind::Name && !l.name.text.empty()) {
        references.push_back({RefKind::Value, l.name.text, l.name.range, {}, feature});
    }
}

void Index::add_unit(const syntax::Module& m, diagnostics::FileId unit) {
    const bool document = unit == 0;
    if (m.kind != syntax::Module::Kind::Missing) {
        symbols.push_back(
            {SymbolKind::Culture, m.name.text, m.name.range, m.header_range, {}, 0, &m});
    }
    for (const syntax::ImportDecl& i : m.imports) {
        symbols.push_back({SymbolKind::Import, i.module, i.range, i.range, {}, 0, &i});
        if (document) {
            references.push_back({RefKind::Module, i.module, i.range, {}, {}});
        }
    }
    for (const syntax::TypeDecl& t : m.types) {
        symbols.push_back({SymbolKind::Type, t.name.text, t.name.range, t.range, {}, 0, &t});
        add_type(t.type, t.name.text, unit, t.range);
    }
    for (const syntax::FeatureDecl& f : m.features) {
        symbols.push_back({SymbolKind::Feature, f.name.text, f.name.range, f.range, {}, 0, &f});
        add_type(f.type, f.name.text, unit, f.range);
    }
    for (const syntax::ArgumentDecl& a : m.arguments) {
        symbols.push_back({a.motion ? SymbolKind::Motion : SymbolKind::Argument,
                           a.name.text,
                           a.name.range,
                           a.range,
                           {},
                           0,
                           &a});
    }
    for (const syntax::TemplateDecl& t : m.templates) {
        symbols.push_back({SymbolKind::Template, t.name.text, t.name.range, t.range, {}, 0, &t});
        add_params(t.params, t.name.text, unit, document);
    }
    for (const syntax::DefDecl& d : m.defs) {
        symbols.push_back({SymbolKind::Def, d.name.text, d.name.range, d.range, {}, 0, &d});
        add_params(d.params, d.name.text, unit, document);
    }
    for (const syntax::AgentDecl& a : m.agents) {
        symbols.push_back({SymbolKind::Agent, a.name.text, a.name.range, a.range, {}, 0, &a});
    }
    for (const syntax::PopulationDecl& p : m.populations) {
        // The keyword is the population's name in outlines; its range is the declaration's
        // first word.
        const SourceRange keyword{p.range.file, p.range.begin, p.range.begin + 10};
        symbols.push_back({SymbolKind::Population, "population", keyword, p.range, {}, 0, &p});
    }
    if (!document) {
        return;
    }
    // References, in the document only (the features look them up by position there).
    for (const syntax::FeatureDecl& f : m.features) {
        if (f.default_value) {
            add_literal(*f.default_value, f.name.text);
        }
    }
    for (const syntax::ArgumentDecl& a : m.arguments) {
        if (a.hypothesis) {
            add_expr(*a.hypothesis, {});
        }
        if (a.fact) {
            add_expr(*a.fact, {});
        }
        if (a.uses_template) {
            references.push_back(
                {RefKind::Template, a.template_name.text, a.template_name.range, {}, {}});
        }
        for (const syntax::ExprPtr& arg : a.template_args) {
            if (arg) {
                add_expr(*arg, {});
            }
        }
        for (const syntax::AttacksClause& clause : a.attacks) {
            for (const syntax::AttackTarget& t : clause.targets) {
                if (t.kind == syntax::AttackTarget::Kind::Below) {
                    continue;
                }
                references.push_back({RefKind::Argument, t.first.text, t.first.range, {}, {}});
                if (t.kind == syntax::AttackTarget::Kind::Range) {
                    references.push_back({RefKind::Argument, t.last.text, t.last.range, {}, {}});
                }
            }
            for (const syntax::Ident& e : clause.except) {
                references.push_back({RefKind::Argument, e.text, e.range, {}, {}});
            }
        }
    }
    for (const syntax::TemplateDecl& t : m.templates) {
        if (t.hypothesis) {
            add_expr(*t.hypothesis, t.name.text);
        }
        if (t.fact) {
            add_expr(*t.fact, t.name.text);
        }
    }
    for (const syntax::DefDecl& d : m.defs) {
        if (d.body) {
            add_expr(*d.body, d.name.text);
        }
    }
    for (const syntax::AgentDecl& a : m.agents) {
        for (const syntax::AgentDecl::Assignment& v : a.values) {
            references.push_back({RefKind::Feature, v.feature.text, v.feature.range, {}, {}});
            add_literal(v.value, v.feature.text);
        }
    }
    for (const syntax::PopulationDecl& p : m.populations) {
        for (const syntax::PopulationDecl::FeatureDistribution& fd : p.features) {
            references.push_back({RefKind::Feature, fd.feature.text, fd.feature.range, {}, {}});
            const syntax::Distribution& d = fd.distribution;
            add_literal(d.low, fd.feature.text);
            add_literal(d.high, fd.feature.text);
            add_literal(d.fixed, fd.feature.text);
            for (const syntax::Distribution::Weight& w : d.weights) {
                add_literal(w.value, fd.feature.text);
            }
        }
        for (const syntax::ExprPtr& c : p.constraints) {
            if (c) {
                add_expr(*c, {});
            }
        }
    }
}

const Symbol* Index::symbol_at(std::uint32_t offset) const {
    for (const Symbol& s : symbols) {
        if (s.kind != SymbolKind::Import && s.kind != SymbolKind::Population &&
            contains(s.name_range, offset)) {
            return &s;
        }
    }
    return nullptr;
}

const Reference* Index::reference_at(std::uint32_t offset) const {
    for (const Reference& r : references) {
        if (contains(r.range, offset)) {
            return &r;
        }
    }
    return nullptr;
}

const Symbol* Index::find(SymbolKind kind, const std::string& name) const {
    for (const Symbol& s : symbols) {
        if (s.kind == kind && s.name == name) {
            return &s;
        }
    }
    return nullptr;
}

std::string Index::enum_owner(const std::string& feature) const {
    const Symbol* f = find(SymbolKind::Feature, feature);
    if (f == nullptr) {
        return feature;
    }
    const auto& decl = *static_cast<const syntax::FeatureDecl*>(f->decl);
    return decl.type.kind == syntax::TypeExpr::Kind::Named ? decl.type.name.text : feature;
}

std::vector<const Symbol*> Index::values_of(const std::string& feature) const {
    const std::string owner = enum_owner(feature);
    std::vector<const Symbol*> out;
    for (const Symbol& s : symbols) {
        if (s.kind == SymbolKind::EnumValue && s.container == owner) {
            out.push_back(&s);
        }
    }
    return out;
}

const Symbol* Index::resolve(const Reference& ref) const {
    auto param = [&]() -> const Symbol* {
        if (ref.scope.empty()) {
            return nullptr;
        }
        for (const Symbol& s : symbols) {
            if (s.kind == SymbolKind::Param && s.container == ref.scope && s.name == ref.name) {
                return &s;
            }
        }
        return nullptr;
    };
    switch (ref.kind) {
    case RefKind::Feature:
        if (const Symbol* p = param()) {
            return p;
        }
        return find(SymbolKind::Feature, ref.name);
    case RefKind::Argument:
        if (const Symbol* m = find(SymbolKind::Motion, ref.name)) {
            return m;
        }
        return find(SymbolKind::Argument, ref.name);
    case RefKind::Template:
        return find(SymbolKind::Template, ref.name);
    case RefKind::Helper:
        return find(SymbolKind::Def, ref.name);
    case RefKind::Type:
        return find(SymbolKind::Type, ref.name);
    case RefKind::Name: {
        if (const Symbol* p = param()) {
            return p;
        }
        if (const Symbol* f = find(SymbolKind::Feature, ref.name)) {
            return f;
        }
        return find(SymbolKind::EnumValue, ref.name);
    }
    case RefKind::Value:
        for (const Symbol* v : values_of(ref.feature)) {
            if (v->name == ref.name) {
                return v;
            }
        }
        return find(SymbolKind::EnumValue, ref.name);
    case RefKind::Module:
        return nullptr;
    }
    return nullptr;
}

} // namespace culture::lsp
