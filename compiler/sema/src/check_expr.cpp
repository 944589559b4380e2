// Expression checking: names are resolved, types checked, helper calls expanded in place, and
// the result is lowered to IR operations the bytecode has (implies, in, ranges become and/or/not
// and comparisons).
#include "checker.h"

#include <fmt/format.h>

namespace culture::sema {

namespace {

using syntax::ExprKind;

constexpr std::string_view kCompareNames[] = {"==", "!=", "<", "<=", ">", ">="};
constexpr std::string_view kBinaryNames[] = {"+", "-", "*", "/", "%", "and", "or", "implies"};

bool is_bare_name(const syntax::Expr& e, const Env& env) {
    return e.kind == ExprKind::Name && env.find(e.name.text) == nullptr;
}

} // namespace

ExprId Checker::check_verifier(const syntax::Expr& e, const Env& env, ExprContext& ctx) {
    const ExprId id = check_expr(e, env, ctx, Type::boolean());
    if (id == ir::kNoExpr) {
        return id;
    }
    if (!matches(out.exprs[id].type, Type::boolean())) {
        report(Code::E031, e.range,
               fmt::format("{} must be a bool expression, but this is {}", ctx.what,
                           type_name(out.exprs[id].type)));
        return ir::kNoExpr;
    }
    return id;
}

bool Checker::bind_params(const std::vector<syntax::Param>& params,
                          const std::vector<syntax::ExprPtr>& args, SourceRange call,
                          SourceRange callee_decl, const std::string& callee, const Env& outer,
                          ExprContext& ctx, Env& bound) {
    if (args.size() != params.size()) {
        report(Code::E033, call,
               fmt::format("`{}` takes {} argument{}, but {} {} given", callee, params.size(),
                           params.size() == 1 ? "" : "s", args.size(),
                           args.size() == 1 ? "was" : "were"));
        note(fmt::format("`{}` is declared here", callee), callee_decl);
        return false;
    }
    bool ok = true;
    for (std::size_t i = 0; i < params.size(); ++i) {
        const syntax::Param& p = params[i];
        const syntax::Expr& arg = *args[i];
        Binding b;
        b.name = p.name.text;
        if (p.kind == syntax::Param::Kind::Feature) {
            b.is_feature = true;
            const Binding* passed =
                arg.kind == ExprKind::Name ? outer.find(arg.name.text) : nullptr;
            if (passed != nullptr && passed->is_feature) {
                b.feature = passed->feature;
            } else if (auto f = arg.kind == ExprKind::Name && passed == nullptr
                                    ? features.find(arg.name.text)
                                    : features.end();
                       f != features.end()) {
                b.feature = f->second;
            } else {
                report(Code::E034, arg.range,
                       arg.kind == ExprKind::Name && passed == nullptr
                           ? fmt::format("unknown feature `{}` (parameter `{}` of `{}` needs a "
                                         "feature name){}",
                                         arg.name.text, p.name.text, callee,
                                         suggest(arg.name.text, features))
                           : fmt::format("parameter `{}` of `{}` needs a feature name, not an "
                                         "expression",
                                         p.name.text, callee));
                ok = false;
                continue;
            }
        } else {
            const std::optional<Type> expected = param_type(p);
            if (!expected) {
                ok = false;
                continue;
            }
            b.value = check_expr(arg, outer, ctx, expected);
            if (b.value == ir::kNoExpr) {
                ok = false;
                continue;
            }
            b.type = out.exprs[b.value].type;
            if (!matches(b.type, *expected)) {
                report(Code::E030, arg.range,
                       fmt::format("parameter `{}` of `{}` is {}, but the argument is {}",
                                   p.name.text, callee, type_name(*expected), type_name(b.type)));
                ok = false;
                continue;
            }
        }
        bound.params.push_back(std::move(b));
    }
    return ok;
}

std::optional<Type> Checker::param_type(const syntax::Param& p) {
    switch (p.kind) {
    case syntax::Param::Kind::Feature:
        return std::nullopt;
    case syntax::Param::Kind::Int:
        return Type::integer();
    case syntax::Param::Kind::Bool:
        return Type::boolean();
    case syntax::Param::Kind::Named:
        break;
    }
    if (types.count(p.type_name.text) == 0) {
        report(Code::E021, p.type_name.range, fmt::format("unknown type `{}`", p.type_name.text));
        return std::nullopt;
    }
    syntax::TypeExpr named;
    named.kind = syntax::TypeExpr::Kind::Named;
    named.name = p.type_name;
    named.range = p.type_name.range;
    return resolve_type(named, p.type_name.text);
}

ExprId Checker::check_expr(const syntax::Expr& e, const Env& env, ExprContext& ctx,
                           std::optional<Type> hint) {
    if (ctx.too_big) {
        return ir::kNoExpr;
    }
    auto make = [&](ir::Op op, Type type, std::initializer_list<ExprId> operands) {
        ir::Expr x;
        x.op = op;
        x.type = type;
        x.range = e.range;
        std::size_t i = 0;
        for (ExprId operand : operands) {
            x.operands[i++] = operand;
        }
        return add(x, ctx);
    };
    auto constant = [&](Type type, std::int32_t value) {
        ir::Expr x;
        x.op = ir::Op::Const;
        x.type = type;
        x.value = value;
        x.range = e.range;
        return add(x, ctx);
    };
    auto type_of = [&](ExprId id) { return out.exprs[id].type; };
    auto expect = [&](ExprId id, Type want, const syntax::Expr& where, std::string_view op) {
        if (id == ir::kNoExpr) {
            return false;
        }
        if (!matches(type_of(id), want)) {
            report(Code::E030, where.range,
                   fmt::format("`{}` needs {} operands, but this is {}", op, type_name(want),
                               type_name(type_of(id))));
            return false;
        }
        return true;
    };
    // The feature a `self.x`/`other.x`/lowest(x) names, through feature parameters.
    auto feature_named = [&](const syntax::Ident& name) -> std::optional<FeatureId> {
        if (const Binding* b = env.find(name.text)) {
            if (b->is_feature) {
                return b->feature;
            }
            report(Code::E046, name.range,
                   fmt::format("`{}` is a value parameter, not a feature; write `{}` alone",
                               name.text, name.text));
            return std::nullopt;
        }
        auto f = features.find(name.text);
        if (f == features.end()) {
            report(Code::E022, name.range,
                   fmt::format("unknown feature `{}`{}", name.text, suggest(name.text, features)));
            return std::nullopt;
        }
        return f->second;
    };

    switch (e.kind) {
    case ExprKind::Int:
        return constant(Type::integer(), static_cast<std::int32_t>(e.int_value));
    case ExprKind::Bool:
        return constant(Type::boolean(), e.bool_value ? 1 : 0);
    case ExprKind::Name: {
        if (const Binding* b = env.find(e.name.text)) {
            if (b->is_feature) {
                report(Code::E046, e.range,
                       fmt::format("`{}` is a feature parameter; read it as `self.{}` or "
                                   "`other.{}`",
                                   e.name.text, e.name.text, e.name.text));
                return ir::kNoExpr;
            }
            return b->value;
        }
        auto found = enum_values.find(e.name.text);
        if (found == enum_values.end()) {
            if (features.count(e.name.text) != 0) {
                report(Code::E023, e.range,
                       fmt::format("`{}` is a feature; read it as `self.{}` or `other.{}`",
                                   e.name.text, e.name.text, e.name.text));
            } else {
                std::vector<std::string> known = names_of(enum_values);
                for (const Binding& b : env.params) {
                    known.push_back(b.name);
                }
                report(Code::E023, e.range,
                       fmt::format("unknown name `{}`: not a parameter nor a value of any enum{}",
                                   e.name.text, base::did_you_mean(e.name.text, known)));
            }
            return ir::kNoExpr;
        }
        const std::vector<EnumValue>& candidates = found->second;
        if (hint && hint->kind == Type::Kind::Error && candidates.size() > 1) {
            return constant(Type::error(), 0); // compared with a feature parameter's value
        }
        if (hint && hint->kind == Type::Kind::Enum) {
            for (const EnumValue& v : candidates) {
                if (v.enum_id == hint->enum_id) {
                    return constant(*hint, v.rank);
                }
            }
            report(Code::E023, e.range,
                   fmt::format("`{}` is not a value of {}{}", e.name.text, type_name(*hint),
                               base::did_you_mean(e.name.text, out.enums[hint->enum_id].values)));
            note(fmt::format("{} is declared here", type_name(*hint)),
                 out.enums[hint->enum_id].range);
            return ir::kNoExpr;
        }
        if (candidates.size() > 1) {
            report(Code::E024, e.range,
                   fmt::format("`{}` is ambiguous: it is a value of {} and of {}; compare it "
                               "with a feature to fix which",
                               e.name.text, type_name(Type::enumeration(candidates[0].enum_id)),
                               type_name(Type::enumeration(candidates[1].enum_id))));
            return ir::kNoExpr;
        }
        return constant(Type::enumeration(candidates[0].enum_id), candidates[0].rank);
    }
    case ExprKind::SelfFeature:
    case ExprKind::OtherFeature: {
        const bool other = e.kind == ExprKind::OtherFeature;
        std::optional<FeatureId> f = feature_named(e.name);
        if (!f) {
            return ir::kNoExpr;
        }
        if (other && !ctx.other_read) {
            ctx.other_read = e.range;
        }
        if (other && !ctx.allow_other) {
            report(ctx.other_code, e.range,
                   fmt::format("{} may read only `self`, but this reads `other.{}`", ctx.what,
                               *f == kAnyFeature ? e.name.text : out.features[*f].name));
            if (ctx.where.file != e.range.file || ctx.where.begin != e.range.begin) {
                note(fmt::format("{} is here", ctx.what), ctx.where);
            }
            return ir::kNoExpr;
        }
        ir::Expr x;
        x.op = other ? ir::Op::LoadOther : ir::Op::LoadSelf;
        x.range = e.range;
        if (*f == kAnyFeature) {
            return add(x, ctx); // its type is Type::error(): any
        }
        x.type = out.features[*f].type;
        x.feature = *f;
        if (x.type.kind == Type::Kind::Error) {
            return ir::kNoExpr;
        }
        return add(x, ctx);
    }
    case ExprKind::Call: {
        const std::string& name = e.name.text;
        const auto& args = e.operands;
        auto arity_error = [&](std::size_t want) {
            report(Code::E033, e.range,
                   fmt::format("`{}` takes {} argument{}, but {} {} given", name, want,
                               want == 1 ? "" : "s", args.size(),
                               args.size() == 1 ? "was" : "were"));
            return ir::kNoExpr;
        };
        if (name == "lowest" || name == "highest") {
            if (args.size() != 1) {
                return arity_error(1);
            }
            if (args[0]->kind != ExprKind::Name) {
                report(Code::E034, args[0]->range,
                       fmt::format("`{}` needs a feature name, not an expression", name));
                return ir::kNoExpr;
            }
            std::optional<FeatureId> f = feature_named(args[0]->name);
            if (!f) {
                return ir::kNoExpr;
            }
            if (*f == kAnyFeature) {
                return constant(Type::error(), 0);
            }
            const ir::Feature& feature = out.features[*f];
            if (feature.type.kind == Type::Kind::Error) {
                return ir::kNoExpr; // its type was reported
            }
            return constant(feature.type, name == "lowest" ? feature.min : feature.max);
        }
        if (name == "min" || name == "max" || name == "abs") {
            const std::size_t want = name == "abs" ? 1 : 2;
            if (args.size() != want) {
                return arity_error(want);
            }
            const ExprId a = check_expr(*args[0], env, ctx, Type::integer());
            const ExprId b = want == 2 ? check_expr(*args[1], env, ctx, Type::integer()) : a;
            const bool ok_a = expect(a, Type::integer(), *args[0], name);
            const bool ok_b = want == 1 || expect(b, Type::integer(), *args[1], name);
            if (!ok_a || !ok_b) {
                return ir::kNoExpr;
            }
            if (want == 1) {
                return make(ir::Op::Abs, Type::integer(), {a});
            }
            return make(name == "min" ? ir::Op::Min : ir::Op::Max, Type::integer(), {a, b});
        }
        auto d = defs.find(name);
        if (d == defs.end()) {
            if (templates.count(name) != 0) {
                report(Code::E021, e.name.range,
                       fmt::format("`{}` is a template: use it as `argument X \"...\" = {}(...)`",
                                   name, name));
            } else {
                std::vector<std::string> known = names_of(defs);
                for (const char* builtin : {"min", "max", "abs", "lowest", "highest"}) {
                    known.emplace_back(builtin);
                }
                std::string hint_text = stdlib_hint(name);
                if (hint_text.empty()) {
                    hint_text = base::did_you_mean(name, known);
                }
                report(Code::E021, e.name.range,
                       fmt::format("unknown helper `{}`{}", name, hint_text));
            }
            return ir::kNoExpr;
        }
        const syntax::DefDecl& def = *d->second;
        if (std::find(ctx.calls.begin(), ctx.calls.end(), &def) != ctx.calls.end() ||
            checking_alone(def)) {
            report(Code::E035, e.range,
                   fmt::format("helper `{}` calls itself; helpers cannot recurse", name));
            note(fmt::format("`{}` is declared here", name), def.name.range);
            return ir::kNoExpr;
        }
        if (ctx.calls.size() >= kMaxHelperDepth) {
            report(Code::E035, e.range,
                   fmt::format("helper calls nested more than {} deep", kMaxHelperDepth));
            return ir::kNoExpr;
        }
        Env bound;
        if (!bind_params(def.params, args, e.range, def.name.range, name, env, ctx, bound) ||
            !def.body) {
            return ir::kNoExpr;
        }
        if (alone_ != nullptr) {
            return call_alone(def, e.range, ctx);
        }
        // The key is made only once something failed: a culture without errors (heavy
        // verifiers make a million calls) never formats one.
        if (!failed_expansions_.empty() &&
            failed_expansions_.count(expansion_key(def, bound, ctx, hint)) != 0) {
            return ir::kNoExpr;
        }
        ctx.calls.push_back(&def);
        expansions.push_back({e.range, fmt::format("helper `{}`", name)});
        const ExprId body = check_expr(*def.body, bound, ctx, hint);
        expansions.pop_back();
        ctx.calls.pop_back();
        if (body == ir::kNoExpr) {
            failed_expansions_.insert(expansion_key(def, bound, ctx, hint));
        }
        return body;
    }
    case ExprKind::Unary: {
        const bool negate = e.unary_op == syntax::UnaryOp::Neg;
        const Type want = negate ? Type::integer() : Type::boolean();
        const ExprId a = check_expr(*e.operands[0], env, ctx, want);
        if (!expect(a, want, *e.operands[0], negate ? "-" : "not")) {
            return ir::kNoExpr;
        }
        return make(negate ? ir::Op::Neg : ir::Op::Not, want, {a});
    }
    case ExprKind::Binary: {
        const auto op = e.binary_op;
        const bool logical = op == syntax::BinaryOp::And || op == syntax::BinaryOp::Or ||
                             op == syntax::BinaryOp::Implies;
        const Type want = logical ? Type::boolean() : Type::integer();
        const std::string_view op_name = kBinaryNames[static_cast<int>(op)];
        const ExprId a = check_expr(*e.operands[0], env, ctx, want);
        const ExprId b = check_expr(*e.operands[1], env, ctx, want);
        const bool ok_a = expect(a, want, *e.operands[0], op_name);
        const bool ok_b = expect(b, want, *e.operands[1], op_name);
        if (!ok_a || !ok_b) {
            return ir::kNoExpr;
        }
        switch (op) {
        case syntax::BinaryOp::Add:
            return make(ir::Op::Add, want, {a, b});
        case syntax::BinaryOp::Sub:
            return make(ir::Op::Sub, want, {a, b});
        case syntax::BinaryOp::Mul:
            return make(ir::Op::Mul, want, {a, b});
        case syntax::BinaryOp::Div:
            return make(ir::Op::Div, want, {a, b});
        case syntax::BinaryOp::Mod:
            return make(ir::Op::Mod, want, {a, b});
        case syntax::BinaryOp::And:
            return make(ir::Op::And, want, {a, b});
        case syntax::BinaryOp::Or:
            return make(ir::Op::Or, want, {a, b});
        case syntax::BinaryOp::Implies: {
            // a implies b == (not a) or b, also in Kleene's logic.
            const ExprId not_a = make(ir::Op::Not, want, {a});
            return not_a == ir::kNoExpr ? not_a : make(ir::Op::Or, want, {not_a, b});
        }
        }
        return ir::kNoExpr;
    }
    case ExprKind::Compare: {
        const syntax::Expr& lhs = *e.operands[0];
        const syntax::Expr& rhs = *e.operands[1];
        // An enum value name takes its type from the other side, so check that side first.
        ExprId a = ir::kNoExpr, b = ir::kNoExpr;
        if (is_bare_name(lhs, env) && !is_bare_name(rhs, env)) {
            b = check_expr(rhs, env, ctx);
            if (b == ir::kNoExpr) {
                return b;
            }
            a = check_expr(lhs, env, ctx, type_of(b));
        } else {
            a = check_expr(lhs, env, ctx);
            if (a == ir::kNoExpr) {
                return a;
            }
            b = check_expr(rhs, env, ctx, type_of(a));
        }
        if (a == ir::kNoExpr || b == ir::kNoExpr) {
            return ir::kNoExpr;
        }
        const Type ta = type_of(a), tb = type_of(b);
        const std::string_view op_name = kCompareNames[static_cast<int>(e.compare_op)];
        const bool equality =
            e.compare_op == syntax::CompareOp::Eq || e.compare_op == syntax::CompareOp::Ne;
        if (!matches(ta, tb)) {
            report(Code::E030, e.range,
                   fmt::format("`{}` compares {} with {}; both sides must have the same type",
                               op_name, type_name(ta), type_name(tb)));
            return ir::kNoExpr;
        }
        if (!equality && (ta.kind == Type::Kind::Bool || tb.kind == Type::Kind::Bool)) {
            report(Code::E030, e.range,
                   fmt::format("`{}` orders ints or values of one enum, not bools", op_name));
            return ir::kNoExpr;
        }
        constexpr ir::Op ops[] = {ir::Op::Eq, ir::Op::Ne, ir::Op::Lt,
                                  ir::Op::Le, ir::Op::Gt, ir::Op::Ge};
        return make(ops[static_cast<int>(e.compare_op)], Type::boolean(), {a, b});
    }
    case ExprKind::InSet: {
        const ExprId x = check_expr(*e.operands[0], env, ctx);
        if (x == ir::kNoExpr) {
            return x;
        }
        const Type tx = type_of(x);
        std::vector<ExprId> tests;
        bool ok = true;
        for (std::size_t i = 1; i < e.operands.size(); ++i) {
            const ExprId v = check_expr(*e.operands[i], env, ctx, tx);
            if (v == ir::kNoExpr) {
                ok = false;
                continue;
            }
            if (!matches(type_of(v), tx)) {
                report(Code::E030, e.operands[i]->range,
                       fmt::format("the set holds {} values, but this is {}", type_name(tx),
                                   type_name(type_of(v))));
                ok = false;
                continue;
            }
            tests.push_back(make(ir::Op::Eq, Type::boolean(), {x, v}));
        }
        if (!ok || tests.empty()) {
            return ir::kNoExpr;
        }
        // A balanced `or` tree keeps the height logarithmic in the size of the set.
        while (tests.size() > 1) {
            std::vector<ExprId> next;
            for (std::size_t i = 0; i + 1 < tests.size(); i += 2) {
                next.push_back(make(ir::Op::Or, Type::boolean(), {tests[i], tests[i + 1]}));
            }
            if (tests.size() % 2 == 1) {
                next.push_back(tests.back());
            }
            tests = std::move(next);
            for (ExprId t : tests) {
                if (t == ir::kNoExpr) {
                    return t;
                }
            }
        }
        return tests.front();
    }
    case ExprKind::InRange: {
        const ExprId x = check_expr(*e.operands[0], env, ctx);
        if (x == ir::kNoExpr) {
            return x;
        }
        const Type tx = type_of(x);
        if (tx.kind == Type::Kind::Bool) {
            report(Code::E030, e.operands[0]->range,
                   fmt::format("`in LO..HI` needs an int or enum value, but this is {}",
                               type_name(tx)));
            return ir::kNoExpr;
        }
        const ExprId lo = check_expr(*e.operands[1], env, ctx, tx);
        const ExprId hi = check_expr(*e.operands[2], env, ctx, tx);
        const bool ok_lo = expect(lo, tx, *e.operands[1], "in");
        const bool ok_hi = expect(hi, tx, *e.operands[2], "in");
        if (!ok_lo || !ok_hi) {
            return ir::kNoExpr;
        }
        const ExprId ge = make(ir::Op::Ge, Type::boolean(), {x, lo});
        const ExprId le = make(ir::Op::Le, Type::boolean(), {x, hi});
        if (ge == ir::kNoExpr || le == ir::kNoExpr) {
            return ir::kNoExpr;
        }
        return make(ir::Op::And, Type::boolean(), {ge, le});
    }
    case ExprKind::If: {
        const ExprId c = check_expr(*e.operands[0], env, ctx, Type::boolean());
        const bool ok_c = expect(c, Type::boolean(), *e.operands[0], "if");
        ExprId t = ir::kNoExpr, f = ir::kNoExpr;
        if (is_bare_name(*e.operands[1], env) && !is_bare_name(*e.operands[2], env)) {
            f = check_expr(*e.operands[2], env, ctx, hint);
            t = check_expr(*e.operands[1], env, ctx, f == ir::kNoExpr ? hint : type_of(f));
        } else {
            t = check_expr(*e.operands[1], env, ctx, hint);
            f = check_expr(*e.operands[2], env, ctx, t == ir::kNoExpr ? hint : type_of(t));
        }
        if (!ok_c || t == ir::kNoExpr || f == ir::kNoExpr) {
            return ir::kNoExpr;
        }
        if (!matches(type_of(t), type_of(f))) {
            report(Code::E030, e.range,
                   fmt::format("the branches of `if` differ: {} and {}", type_name(type_of(t)),
                               type_name(type_of(f))));
            return ir::kNoExpr;
        }
        const bool any = type_of(t).kind == Type::Kind::Error;
        return make(ir::Op::Select, any ? type_of(f) : type_of(t), {c, t, f});
    }
    }
    return ir::kNoExpr;
}

// What decides how a helper's body checks: the helper, what each parameter is bound to (a
// feature, or a value's type), whether `other` may be read, and the expected type.
std::string Checker::expansion_key(const syntax::DefDecl& def, const Env& bound,
                                   const ExprContext& ctx, std::optional<Type> hint) {
    std::string key = fmt::format("{}:{}:{}", static_cast<const void*>(&def), ctx.allow_other,
                                  hint ? static_cast<int>(hint->kind) : -1);
    if (hint) {
        key += fmt::format(".{}", hint->enum_id);
    }
    for (const Binding& b : bound.params) {
        key += b.is_feature ? fmt::format(":f{}", b.feature)
                            : fmt::format(":t{}.{}", static_cast<int>(b.type.kind), b.type.enum_id);
    }
    return key;
}

} // namespace culture::sema
