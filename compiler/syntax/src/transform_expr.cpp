#include "culture/syntax/parse.h"
#include "transformer.h"

#include <algorithm>

namespace culture::syntax {

using diagnostics::Code;

ExprPtr Transformer::error_expr(SourceRange where) const {
    auto e = std::make_unique<Expr>();
    e->kind = ExprKind::Int;
    e->range = where;
    return e;
}

// Builds an interior node and keeps the tree's height bounded: a taller tree is reported once
// and replaced by a placeholder, so later passes can recurse safely.
ExprPtr Transformer::make(ExprKind kind, SourceRange where, std::vector<ExprPtr> operands) {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->range = where;
    std::uint32_t tallest = 0;
    for (const ExprPtr& operand : operands) {
        tallest = std::max(tallest, operand->height);
    }
    e->height = tallest + 1;
    e->operands = std::move(operands);
    if (e->height > kMaxExprHeight) {
        if (!height_reported_) {
            height_reported_ = true;
            diags_.report(Code::E004, where,
                          "expression too deeply nested (more than " +
                              std::to_string(kMaxExprHeight) + " levels); split it with `def`");
        }
        return error_expr(where);
    }
    return e;
}

namespace {

SourceRange span(const ExprPtr& first, const ExprPtr& last) {
    return {first->range.file, first->range.begin, std::max(first->range.end, last->range.end)};
}

} // namespace

ExprPtr Transformer::transformExpr(P::ExprContext* ctx) {
    if (auto* i = dynamic_cast<P::IfExprContext*>(ctx)) {
        std::vector<ExprPtr> parts;
        parts.push_back(transformExpr(i->expr(0)));
        parts.push_back(transformExpr(i->expr(1)));
        parts.push_back(transformExpr(i->expr(2)));
        return make(ExprKind::If, range(ctx), std::move(parts));
    }
    if (auto* p = dynamic_cast<P::PlainExprContext*>(ctx)) {
        return transformImplies(p->impliesExpr());
    }
    return error_expr(range(ctx));
}

// `a implies b implies c` groups to the right, as in logic.
ExprPtr Transformer::transformImplies(P::ImpliesExprContext* ctx) {
    if (ctx == nullptr) {
        return error_expr({id_, 0, 0});
    }
    ExprPtr left = transformOr(ctx->orExpr());
    if (ctx->IMPLIES() == nullptr) {
        return left;
    }
    ExprPtr right = transformImplies(ctx->impliesExpr());
    const SourceRange where = span(left, right);
    std::vector<ExprPtr> parts;
    parts.push_back(std::move(left));
    parts.push_back(std::move(right));
    ExprPtr e = make(ExprKind::Binary, where, std::move(parts));
    e->binary_op = BinaryOp::Implies;
    return e;
}

ExprPtr Transformer::transformOr(P::OrExprContext* ctx) {
    if (ctx == nullptr || ctx->andExpr().empty()) {
        return error_expr(range(ctx));
    }
    ExprPtr left = transformAnd(ctx->andExpr(0));
    for (std::size_t i = 1; i < ctx->andExpr().size(); ++i) {
        ExprPtr right = transformAnd(ctx->andExpr(i));
        const SourceRange where = span(left, right);
        std::vector<ExprPtr> parts;
        parts.push_back(std::move(left));
        parts.push_back(std::move(right));
        left = make(ExprKind::Binary, where, std::move(parts));
        left->binary_op = BinaryOp::Or;
    }
    return left;
}

ExprPtr Transformer::transformAnd(P::AndExprContext* ctx) {
    if (ctx == nullptr || ctx->notExpr().empty()) {
        return error_expr(range(ctx));
    }
    ExprPtr left = transformNot(ctx->notExpr(0));
    for (std::size_t i = 1; i < ctx->notExpr().size(); ++i) {
        ExprPtr right = transformNot(ctx->notExpr(i));
        const SourceRange where = span(left, right);
        std::vector<ExprPtr> parts;
        parts.push_back(std::move(left));
        parts.push_back(std::move(right));
        left = make(ExprKind::Binary, where, std::move(parts));
        left->binary_op = BinaryOp::And;
    }
    return left;
}

ExprPtr Transformer::transformNot(P::NotExprContext* ctx) {
    if (auto* n = dynamic_cast<P::NegationContext*>(ctx)) {
        std::vector<ExprPtr> parts;
        parts.push_back(transformNot(n->notExpr()));
        ExprPtr e = make(ExprKind::Unary, range(ctx), std::move(parts));
        e->unary_op = UnaryOp::Not;
        return e;
    }
    if (auto* p = dynamic_cast<P::PlainNotContext*>(ctx)) {
        return transformComparison(p->comparison());
    }
    return error_expr(range(ctx));
}

ExprPtr Transformer::transformComparison(P::ComparisonContext* ctx) {
    if (ctx == nullptr) {
        return error_expr({id_, 0, 0});
    }
    ExprPtr left = transformAdditive(ctx->additive());
    P::ComparisonTailContext* tail = ctx->comparisonTail();
    if (tail == nullptr) {
        return left;
    }
    const SourceRange where = range(ctx);
    std::vector<ExprPtr> parts;
    parts.push_back(std::move(left));
    if (auto* c = dynamic_cast<P::CompareTailContext*>(tail)) {
        parts.push_back(transformAdditive(c->additive()));
        ExprPtr e = make(ExprKind::Compare, where, std::move(parts));
        const std::string op = c->compareOp() != nullptr ? c->compareOp()->getText() : "==";
        e->compare_op = op == "==" ? CompareOp::Eq
                        : op == "!=" ? CompareOp::Ne
                        : op == "<"  ? CompareOp::Lt
                        : op == "<=" ? CompareOp::Le
                        : op == ">"  ? CompareOp::Gt
                                     : CompareOp::Ge;
        return e;
    }
    if (auto* s = dynamic_cast<P::InSetTailContext*>(tail)) {
        for (P::AdditiveContext* element : s->additive()) {
            parts.push_back(transformAdditive(element));
        }
        return make(ExprKind::InSet, where, std::move(parts));
    }
    if (auto* r = dynamic_cast<P::InRangeTailContext*>(tail)) {
        parts.push_back(transformAdditive(r->additive(0)));
        parts.push_back(transformAdditive(r->additive(1)));
        return make(ExprKind::InRange, where, std::move(parts));
    }
    return std::move(parts.front());
}

ExprPtr Transformer::transformAdditive(P::AdditiveContext* ctx) {
    if (ctx == nullptr || ctx->multiplicative().empty()) {
        return error_expr(range(ctx));
    }
    ExprPtr left = transformMultiplicative(ctx->multiplicative(0));
    for (std::size_t i = 1; i < ctx->multiplicative().size(); ++i) {
        ExprPtr right = transformMultiplicative(ctx->multiplicative(i));
        const SourceRange where = span(left, right);
        const bool plus = i - 1 < ctx->addOp().size() && ctx->addOp(i - 1)->getText() == "+";
        std::vector<ExprPtr> parts;
        parts.push_back(std::move(left));
        parts.push_back(std::move(right));
        left = make(ExprKind::Binary, where, std::move(parts));
        left->binary_op = plus ? BinaryOp::Add : BinaryOp::Sub;
    }
    return left;
}

ExprPtr Transformer::transformMultiplicative(P::MultiplicativeContext* ctx) {
    if (ctx == nullptr || ctx->unary().empty()) {
        return error_expr(range(ctx));
    }
    ExprPtr left = transformUnary(ctx->unary(0));
    for (std::size_t i = 1; i < ctx->unary().size(); ++i) {
        ExprPtr right = transformUnary(ctx->unary(i));
        const SourceRange where = span(left, right);
        const std::string op = i - 1 < ctx->mulOp().size() ? ctx->mulOp(i - 1)->getText() : "*";
        std::vector<ExprPtr> parts;
        parts.push_back(std::move(left));
        parts.push_back(std::move(right));
        left = make(ExprKind::Binary, where, std::move(parts));
        left->binary_op = op == "*" ? BinaryOp::Mul : op == "/" ? BinaryOp::Div : BinaryOp::Mod;
    }
    return left;
}

ExprPtr Transformer::transformUnary(P::UnaryContext* ctx) {
    if (auto* n = dynamic_cast<P::NegateContext*>(ctx)) {
        // `-5` is the literal -5 (so that -2147483648 fits); `-x` negates.
        if (auto* plain = dynamic_cast<P::PlainUnaryContext*>(n->unary())) {
            if (auto* lit = dynamic_cast<P::IntLiteralContext*>(plain->primary())) {
                ExprPtr e = error_expr(range(ctx));
                e->int_value = transformInt(lit->INT(), true);
                return e;
            }
        }
        std::vector<ExprPtr> parts;
        parts.push_back(transformUnary(n->unary()));
        ExprPtr e = make(ExprKind::Unary, range(ctx), std::move(parts));
        e->unary_op = UnaryOp::Neg;
        return e;
    }
    if (auto* p = dynamic_cast<P::PlainUnaryContext*>(ctx)) {
        return transformPrimary(p->primary());
    }
    return error_expr(range(ctx));
}

ExprPtr Transformer::transformPrimary(P::PrimaryContext* ctx) {
    const SourceRange where = range(ctx);
    if (auto* i = dynamic_cast<P::IntLiteralContext*>(ctx)) {
        ExprPtr e = error_expr(where);
        e->int_value = transformInt(i->INT(), false);
        return e;
    }
    if (dynamic_cast<P::TrueLiteralContext*>(ctx) != nullptr ||
        dynamic_cast<P::FalseLiteralContext*>(ctx) != nullptr) {
        ExprPtr e = error_expr(where);
        e->kind = ExprKind::Bool;
        e->bool_value = dynamic_cast<P::TrueLiteralContext*>(ctx) != nullptr;
        return e;
    }
    if (auto* s = dynamic_cast<P::SelfFeatureContext*>(ctx)) {
        ExprPtr e = error_expr(where);
        e->kind = ExprKind::SelfFeature;
        e->name = ident(s->IDENT());
        return e;
    }
    if (auto* o = dynamic_cast<P::OtherFeatureContext*>(ctx)) {
        ExprPtr e = error_expr(where);
        e->kind = ExprKind::OtherFeature;
        e->name = ident(o->IDENT());
        return e;
    }
    if (auto* c = dynamic_cast<P::CallContext*>(ctx)) {
        ExprPtr e = make(ExprKind::Call, where, transformCallArgs(c->callArgs()));
        e->name = ident(c->IDENT());
        return e;
    }
    if (auto* n = dynamic_cast<P::NameContext*>(ctx)) {
        ExprPtr e = error_expr(where);
        e->kind = ExprKind::Name;
        e->name = ident(n->IDENT());
        return e;
    }
    if (auto* p = dynamic_cast<P::ParensContext*>(ctx)) {
        ExprPtr inner = transformExpr(p->expr());
        inner->range = where; // the parentheses belong to the operand for carets
        return inner;
    }
    return error_expr(where);
}

std::vector<ExprPtr> Transformer::transformCallArgs(P::CallArgsContext* ctx) {
    std::vector<ExprPtr> out;
    if (ctx == nullptr) {
        return out;
    }
    for (P::ExprContext* e : ctx->expr()) {
        out.push_back(transformExpr(e));
    }
    return out;
}

} // namespace culture::syntax
