#include "checker.h"
#include "culture/base/suggest.h"
#include "culture/model/culture.h"

#include <algorithm>
#include <fmt/format.h>
#include <limits>

namespace culture::sema {

diagnostics::Diagnostic* Checker::report(Code code, SourceRange range, std::string message) {
    const std::uint64_t key = place_key(code, range);
    // A declaration checked on its own (check_declarations.cpp) repeats no error that a use of
    // it, or another declaration expanding it, reported at this place already; the errors of
    // an imported module's declarations say where the module is imported.
    const bool error = code_severity(code) == diagnostics::Severity::Error;
    if (error && !placed_.insert(key).second && alone_ != nullptr) {
        last_suppressed_ = true;
        return nullptr;
    }
    diagnostics::Diagnostic* d = report_once(code, range, key, std::move(message));
    if (d != nullptr && alone_ != nullptr) {
        for (const auto& [text, where] : alone_->notes) {
            diags_.note(text, where);
        }
    }
    return d;
}

diagnostics::Diagnostic* Checker::report_once(Code code, SourceRange range, std::uint64_t key,
                                              std::string message) {
    // Inside a helper or template expanded for the culture, the author's line is the use
    // site (the outermost one); the place inside the module becomes a note, as rustc does for
    // macros. Errors in the call's own arguments are outside every expansion's range.
    if (!expansions.empty() && code_severity(code) == diagnostics::Severity::Error) {
        const Expansion& use = expansions.front();
        const bool in_arguments = range.file == use.site.file && range.begin >= use.site.begin &&
                                  range.end <= use.site.end;
        if (!in_arguments) {
            const std::uint64_t use_key = place_key(code, use.site);
            last_suppressed_ = !reported_.insert(use_key).second;
            if (last_suppressed_) {
                return nullptr;
            }
            diagnostics::Diagnostic* d = &diags_.report(code, use.site, std::move(message));
            // "helper `a`, then helper `b`"; a long chain names its two ends.
            std::string chain = expansions.front().what;
            if (expansions.size() > 3) {
                chain += fmt::format(", {} more, then {}", expansions.size() - 2,
                                     expansions.back().what);
            } else {
                for (std::size_t i = 1; i < expansions.size(); ++i) {
                    chain += ", then " + expansions[i].what;
                }
            }
            diags_.note(fmt::format("the error is inside {}, here", chain), range);
            return d;
        }
    }
    last_suppressed_ = !reported_.insert(key).second;
    if (last_suppressed_) {
        return nullptr;
    }
    return &diags_.report(code, range, std::move(message));
}

void Checker::note(std::string message, SourceRange range) {
    if (!last_suppressed_) {
        diags_.note(std::move(message), range);
    }
}

ExprId Checker::add(ir::Expr e, ExprContext& ctx) {
    std::uint32_t tallest = 0;
    std::uint64_t size = 1;
    for (int i = 0; i < ir::arity(e.op); ++i) {
        if (e.operands[static_cast<std::size_t>(i)] == ir::kNoExpr) {
            return ir::kNoExpr; // an operand failed (and was reported)
        }
        const ir::Expr& operand = out.exprs[e.operands[static_cast<std::size_t>(i)]];
        tallest = std::max(tallest, operand.height);
        size += operand.size;
    }
    e.height = tallest + 1;
    // Both the nodes made (memory) and the tree they stand for (what codegen emits, and every
    // pass that walks the verifier): `def h(v: int) = v + v` makes one node per call, but
    // h(h(...h(self.x)...)) nested 40 deep is a tree of 2^40 operations.
    e.size = static_cast<std::uint32_t>(std::min<std::uint64_t>(size, kMaxVerifierNodes + 1));
    if (++ctx.nodes > kMaxVerifierNodes || e.size > kMaxVerifierNodes) {
        if (!ctx.too_big) {
            ctx.too_big = true;
            report(Code::E004, ctx.where,
                   fmt::format("{} grows beyond {} operations once its helpers are expanded",
                               ctx.what, kMaxVerifierNodes));
        }
        return ir::kNoExpr;
    }
    if (e.height > kMaxIrHeight) {
        if (!ctx.height_reported) {
            ctx.height_reported = true;
            report(Code::E004, ctx.where,
                   fmt::format("{} is nested more than {} levels deep once its helpers are "
                               "expanded",
                               ctx.what, kMaxIrHeight));
        }
        return ir::kNoExpr;
    }
    out.exprs.push_back(e);
    return static_cast<ExprId>(out.exprs.size() - 1);
}

// Types, helpers and templates of every loaded module and of the culture share one namespace.
void Checker::declare_module_items(const syntax::Module& module) {
    for (const syntax::TypeDecl& t : module.types) {
        auto [it, inserted] = types.try_emplace(t.name.text, &t);
        if (!inserted) {
            report(Code::E020, t.name.range, fmt::format("type `{}` declared twice", t.name.text));
            note("first declared here", it->second->name.range);
        }
    }
    for (const syntax::DefDecl& d : module.defs) {
        static const std::unordered_set<std::string> kBuiltins = {"min", "max", "abs", "lowest",
                                                                  "highest"};
        if (kBuiltins.count(d.name.text) != 0) {
            report(Code::E020, d.name.range,
                   fmt::format("`{}` is a built-in function and cannot be redefined", d.name.text));
            continue;
        }
        auto [it, inserted] = defs.try_emplace(d.name.text, &d);
        if (!inserted) {
            report(Code::E020, d.name.range,
                   fmt::format("helper `{}` declared twice", d.name.text));
            note("first declared here", it->second->name.range);
        }
    }
    for (const syntax::TemplateDecl& t : module.templates) {
        auto [it, inserted] = templates.try_emplace(t.name.text, &t);
        if (!inserted) {
            report(Code::E020, t.name.range,
                   fmt::format("template `{}` declared twice", t.name.text));
            note("first declared here", it->second->name.range);
        }
    }
}

void Checker::check_header(const syntax::Module& main) {
    out.name = main.name.text;
    out.description = main.description;
    if (main.kind == syntax::Module::Kind::Module) {
        report(Code::E010, main.header_range,
               "this file is a module; compile a culture that imports it instead");
    }
    if (main.accounting) {
        if (main.accounting->text == "per_argument") {
            out.accounting = ir::Accounting::PerArgument;
        } else if (main.accounting->text == "per_feature") {
            out.accounting = ir::Accounting::PerFeature;
        } else {
            report(Code::E013, main.accounting->range,
                   fmt::format("unknown accounting mode `{}`; expected per_argument or "
                               "per_feature",
                               main.accounting->text));
        }
    }
    if (main.budget) {
        if (*main.budget < 0) {
            report(Code::E017, main.budget_range, "the budget cannot be negative");
        } else if (*main.budget > model::kMaxBudget) {
            report(Code::E017, main.budget_range,
                   fmt::format("the budget is at most {} (2^31 - 1 is reserved for `unlimited`: "
                               "omit `budget` for no limit)",
                               model::kMaxBudget));
        } else {
            out.budget = static_cast<std::int32_t>(*main.budget);
        }
    }
}

std::optional<Type> Checker::resolve_type(const syntax::TypeExpr& t, const std::string& owner) {
    switch (t.kind) {
    case syntax::TypeExpr::Kind::Bool:
        return Type::boolean();
    case syntax::TypeExpr::Kind::Int:
        if (t.low > t.high) {
            report(Code::E036, t.range,
                   fmt::format("empty int range {}..{}: the low bound is above the high bound",
                               t.low, t.high));
            return std::nullopt;
        }
        return Type::integer();
    case syntax::TypeExpr::Kind::Enum: {
        ir::EnumType e;
        e.name = owner;
        e.range = t.range;
        const auto id = static_cast<ir::EnumId>(out.enums.size());
        std::unordered_map<std::string, SourceRange> seen;
        for (const syntax::Ident& v : t.values) {
            auto [it, inserted] = seen.try_emplace(v.text, v.range);
            if (!inserted) {
                report(Code::E037, v.range, fmt::format("enum value `{}` listed twice", v.text));
                note("first listed here", it->second);
                continue;
            }
            enum_values[v.text].push_back({id, static_cast<std::int32_t>(e.values.size())});
            e.values.push_back(v.text);
        }
        out.enums.push_back(std::move(e));
        return Type::enumeration(id);
    }
    case syntax::TypeExpr::Kind::Named: {
        // The chain of names is followed in a loop (a long chain of aliases needs no deep
        // recursion) until a type that is not a name; a name met twice closes a cycle.
        std::vector<const syntax::TypeDecl*> chain;
        std::unordered_set<const syntax::TypeDecl*> seen;
        const syntax::TypeExpr* at = &t;
        std::optional<std::optional<Type>> resolved; // unset: the chain goes on
        while (!resolved && at->kind == syntax::TypeExpr::Kind::Named) {
            auto it = types.find(at->name.text);
            if (it == types.end()) {
                report(Code::E021, at->name.range, fmt::format("unknown type `{}`", at->name.text));
                resolved.emplace(std::nullopt);
            } else if (auto cached = resolved_types.find(it->second);
                       cached != resolved_types.end()) {
                resolved.emplace(cached->second);
            } else if (!seen.insert(it->second).second) {
                std::string cycle;
                for (auto from = std::find(chain.begin(), chain.end(), it->second);
                     from != chain.end(); ++from) {
                    cycle += (*from)->name.text + " -> ";
                }
                report(Code::E021, at->name.range,
                       fmt::format("type `{}` is defined in terms of itself ({}{})", at->name.text,
                                   cycle, at->name.text));
                resolved.emplace(std::nullopt);
            } else {
                chain.push_back(it->second);
                at = &it->second->type;
            }
        }
        if (!resolved) {
            // A named int type keeps its bounds in the TypeDecl; features copy them below.
            resolved = resolve_type(*at, chain.back()->name.text);
        }
        for (const syntax::TypeDecl* decl : chain) {
            resolved_types[decl] = *resolved;
        }
        return *resolved;
    }
    }
    return std::nullopt;
}

namespace {

// The int bounds a type expression denotes, following `type` names.
std::pair<std::int64_t, std::int64_t> int_bounds(const syntax::TypeExpr& t, const Checker& c) {
    const syntax::TypeExpr* at = &t; // resolved: the chain of names ends
    while (at->kind == syntax::TypeExpr::Kind::Named) {
        auto it = c.types.find(at->name.text);
        if (it == c.types.end()) {
            break;
        }
        at = &it->second->type;
    }
    return {at->low, at->high};
}

} // namespace

void Checker::check_features(const syntax::Module& main) {
    std::size_t held_values = 0; // held by the enum features so far (kMaxFeatureValues)
    for (const syntax::FeatureDecl& f : main.features) {
        auto [it, inserted] =
            features.try_emplace(f.name.text, static_cast<FeatureId>(out.features.size()));
        if (!inserted) {
            report(Code::E020, f.name.range,
                   fmt::format("feature `{}` declared twice", f.name.text));
            note("first declared here", out.features[it->second].range);
            continue;
        }
        ir::Feature feature;
        feature.name = f.name.text;
        feature.range = f.name.range;
        std::optional<Type> type = resolve_type(f.type, f.name.text);
        feature.type = type.value_or(Type::error());
        if (type) {
            switch (type->kind) {
            case Type::Kind::Int: {
                auto [low, high] = int_bounds(f.type, *this);
                feature.min = static_cast<std::int32_t>(low);
                feature.max = static_cast<std::int32_t>(high);
                break;
            }
            case Type::Kind::Bool:
                feature.max = 1;
                break;
            case Type::Kind::Enum:
                feature.max = static_cast<std::int32_t>(out.enums[type->enum_id].values.size()) - 1;
                if (feature.max < 0) {
                    report(Code::E036, f.type.range, "an enum needs at least one value");
                }
                if (held_values <= kMaxFeatureValues) {
                    held_values += out.enums[type->enum_id].values.size();
                    if (held_values > kMaxFeatureValues) {
                        report(Code::E062, f.type.range,
                               fmt::format("`{}` brings the values its enum features hold to {} "
                                           "(each holds its type's values), past the limit of {}",
                                           f.name.text, held_values, kMaxFeatureValues));
                    }
                }
                break;
            case Type::Kind::Error:
                break;
            }
        }
        if (f.cost) {
            if (*f.cost < 0) {
                report(Code::E045, f.cost_range, "a privacy cost cannot be negative");
            }
            feature.cost = static_cast<std::int32_t>(*f.cost);
        }
        feature.label = f.label;
        feature.unit = f.unit;
        feature.unit_plural = f.unit_plural;
        if (!f.phrase_true.empty() && type && type->kind != Type::Kind::Bool) {
            report(Code::E064, f.phrase_range,
                   fmt::format("`phrase` is for bool features, and `{}` is {}: its values are "
                               "disclosed as \"my {} is VALUE\" (give a `label` to name it)",
                               f.name.text, type_name(*type), f.name.text));
        } else {
            feature.phrase_true = f.phrase_true;
            feature.phrase_false = f.phrase_false;
        }
        out.features.push_back(std::move(feature));
        if (f.default_value && type) {
            out.features.back().default_value =
                literal_value(*f.default_value, it->second, "the default");
        }
        // A default that was wrong (reported here) still says the author meant one: agents
        // that omit the feature are not reported again for it (E042).
        default_written.push_back(f.default_value.has_value());
    }
    if (out.features.size() > 0xffff) {
        report(Code::E038, main.header_range, "a culture can have at most 65535 features");
    }
}

std::optional<std::int32_t> Checker::literal_value(const syntax::Literal& l, FeatureId id,
                                                   std::string_view what) {
    const ir::Feature& f = out.features.at(id);
    switch (f.type.kind) {
    case Type::Kind::Error:
        return std::nullopt;
    case Type::Kind::Int:
        if (l.kind != syntax::Literal::Kind::Int) {
            report(
                Code::E038, l.range,
                fmt::format("{} of `{}` must be an integer in {}..{}", what, f.name, f.min, f.max));
            return std::nullopt;
        }
        if (l.int_value < f.min || l.int_value > f.max) {
            report(Code::E038, l.range,
                   fmt::format("{} of `{}` is {}, outside its domain {}..{}", what, f.name,
                               l.int_value, f.min, f.max));
            note(fmt::format("`{}` is declared here", f.name), f.range);
            return std::nullopt;
        }
        return static_cast<std::int32_t>(l.int_value);
    case Type::Kind::Bool:
        if (l.kind != syntax::Literal::Kind::Bool) {
            report(Code::E038, l.range,
                   fmt::format("{} of `{}` must be true or false", what, f.name));
            return std::nullopt;
        }
        return l.bool_value ? 1 : 0;
    case Type::Kind::Enum: {
        const ir::EnumType& e = out.enums[f.type.enum_id];
        if (l.kind == syntax::Literal::Kind::Name) {
            auto at = std::find(e.values.begin(), e.values.end(), l.name.text);
            if (at != e.values.end()) {
                return static_cast<std::int32_t>(at - e.values.begin());
            }
        }
        std::string values;
        for (std::size_t i = 0; i < e.values.size() && i < 12; ++i) {
            values += (i ? ", " : "") + e.values[i];
        }
        // A misspelt value is the common case: suggest the nearest, as E023 does in expressions.
        const std::string hint = l.kind == syntax::Literal::Kind::Name
                                     ? base::did_you_mean(l.name.text, e.values)
                                     : std::string{};
        report(Code::E038, l.range,
               fmt::format("{} of `{}` must be one of its values: {}{}{}", what, f.name, values,
                           e.values.size() > 12 ? ", ..." : "", hint));
        note(fmt::format("`{}` is declared here", f.name), f.range);
        return std::nullopt;
    }
    }
    return std::nullopt;
}

} // namespace culture::sema
