// Every declaration is checked, used or not: each `type` is resolved, and each helper body and
// template verifier is checked once on its own, with its value parameters bound to their
// declared types and its `feature` parameters to kAnyFeature (a feature of any type), so that
// only what is wrong whatever the parameters name is reported. A call in it is not expanded
// but typed by the helper's own check (any type where that depends on a feature parameter).
// Names resolve as at a use: over the culture being checked and everything it imports (a
// module checked alone has no features). Runs after the uses; an error a use reported at the
// same place already is not repeated.
#include "checker.h"

#include <fmt/format.h>

namespace culture::sema {

namespace {

// The parameters as values of their declared types: placeholders that nothing evaluates.
Env declared_params(Checker& c, const std::vector<syntax::Param>& params, ExprContext& ctx) {
    Env env;
    for (const syntax::Param& p : params) {
        Binding b;
        b.name = p.name.text;
        if (p.kind == syntax::Param::Kind::Feature) {
            b.is_feature = true;
            b.feature = kAnyFeature;
        } else {
            ir::Expr value;
            value.type = c.param_type(p).value_or(Type::error()); // unknown: reported, any
            value.range = p.name.range;
            b.type = value.type;
            b.value = c.add(value, ctx);
        }
        env.params.push_back(std::move(b));
    }
    return env;
}

} // namespace

void Checker::check_declarations(const std::vector<DeclarationFile>& files) {
    // What checking adds to the IR (placeholders, the enums of unused types) is dropped again:
    // the culture is what its arguments use.
    const std::size_t exprs = out.exprs.size();
    const std::size_t enums = out.enums.size();
    for (const DeclarationFile& file : files) {
        for (const syntax::DefDecl& d : file.module->defs) {
            alone_defs_[&d].file = &file;
        }
    }
    for (const DeclarationFile& file : files) {
        alone_ = &file;
        for (const syntax::TypeDecl& t : file.module->types) {
            auto declared = types.find(t.name.text);
            if (declared != types.end() && declared->second == &t) { // not a duplicate
                syntax::TypeExpr named;
                named.kind = syntax::TypeExpr::Kind::Named;
                named.name = t.name;
                named.range = t.name.range;
                resolve_type(named, t.name.text);
            }
        }
        for (const syntax::DefDecl& d : file.module->defs) {
            def_alone(d);
        }
        for (const syntax::TemplateDecl& t : file.module->templates) {
            if (!template_has_fact(t)) {
                continue;
            }
            ExprContext hypothesis_ctx;
            hypothesis_ctx.allow_other = false;
            hypothesis_ctx.what = fmt::format("the hypothesis of template `{}`", t.name.text);
            ExprContext fact_ctx;
            fact_ctx.what = fmt::format("the fact of template `{}`", t.name.text);
            fact_ctx.where = t.fact->range;
            const Env env = declared_params(*this, t.params, fact_ctx);
            if (t.hypothesis) {
                hypothesis_ctx.where = t.hypothesis->range;
                check_verifier(*t.hypothesis, env, hypothesis_ctx);
            }
            check_verifier(*t.fact, env, fact_ctx);
        }
    }
    alone_ = nullptr;
    alone_defs_.clear();
    out.exprs.resize(exprs);
    out.enums.resize(enums);
}

std::optional<Type> Checker::def_alone(const syntax::DefDecl& d) {
    AloneDef& state = alone_defs_[&d];
    if (state.done || state.checking || !d.body) {
        return state.type;
    }
    state.checking = true;
    const DeclarationFile* caller = alone_;
    alone_ = state.file;
    ExprContext ctx;
    ctx.what = fmt::format("the body of helper `{}`", d.name.text);
    ctx.where = d.body->range;
    ctx.calls.push_back(&d);
    const Env env = declared_params(*this, d.params, ctx);
    const ExprId body = check_expr(*d.body, env, ctx, Type::error());
    alone_ = caller;
    state.checking = false; // an unordered_map's entries stay where they are
    state.done = true;
    state.other_read = ctx.other_read;
    state.type = body == ir::kNoExpr ? std::nullopt : std::optional<Type>(out.exprs[body].type);
    return state.type;
}

bool Checker::checking_alone(const syntax::DefDecl& def) const {
    auto it = alone_defs_.find(&def);
    return it != alone_defs_.end() && it->second.checking;
}

ExprId Checker::call_alone(const syntax::DefDecl& def, SourceRange call, ExprContext& ctx) {
    // Helpers checked for calls nest at most as deep as uses may expand them; deeper, the call
    // is typed any and the helper is checked in its turn (the depth is an error of the uses).
    std::optional<Type> type = Type::error();
    if (alone_depth_ < kMaxHelperDepth) {
        ++alone_depth_;
        type = def_alone(def);
        --alone_depth_;
    }
    if (!type) {
        return ir::kNoExpr; // reported in the helper
    }
    if (const std::optional<SourceRange> read = alone_defs_[&def].other_read) {
        ctx.other_read = ctx.other_read.value_or(*read);
        // Not where a use expanding the helper reported that read already.
        if (!ctx.allow_other && placed_.count(place_key(ctx.other_code, *read)) == 0) {
            report(ctx.other_code, call,
                   fmt::format("{} may read only `self`, but helper `{}` reads `other`", ctx.what,
                               def.name.text));
            note("`other` is read here", *read);
        }
        if (!ctx.allow_other) {
            return ir::kNoExpr;
        }
    }
    ir::Expr value;
    value.type = *type;
    value.range = call;
    return add(value, ctx);
}

} // namespace culture::sema
