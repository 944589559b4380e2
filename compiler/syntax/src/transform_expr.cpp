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
        return error_expr(where);
    }
    return e;
}

namespace {

// Counts the recursion of transformExpr; a left-associated chain `a or b or c ...` is as deep
// in the parse tree as it is long, so the bound applies there too.
class DepthGuard {
  public:
    explicit DepthGuard(std::uint32_t& depth) : depth_(depth) { ++depth_; }
    ~DepthGuard() { --depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;

  private:
    std::uint32_t& depth_;
};

} // namespace

ExprPtr Transformer::transformExpr(P::ExprContext* ctx) {
    const SourceRange where = range(ctx);
    if (ctx == nullptr) {
        return error_expr(where);
    }
    DepthGuard guard(depth_);
    if (depth_ > kMaxExprHeight) {
        if (!height_reported_) {
            height_reported_ = true;
            diags_.report(Code::E004, where,
                          "expression too deeply nested (more than " +
                              std::to_string(kMaxExprHeight) + " levels); split it with `def`");
        }
        return error_expr(where);
    }
    if (auto* e = dynamic_cast<P::OrExprContext*>(ctx)) {
        return transformBinary(e->expr(0), e->expr(1), BinaryOp::Or, where);
    }
    if (auto* e = dynamic_cast<P::AndExprContext*>(ctx)) {
        return transformBinary(e->expr(0), e->expr(1), BinaryOp::And, where);
    }
    if (auto* e = dynamic_cast<P::ImpliesExprContext*>(ctx)) {
        return transformBinary(e->expr(0), e->expr(1), BinaryOp::Implies, where);
    }
    if (auto* e = dynamic_cast<P::AddExprContext*>(ctx)) {
        const bool plus = e->addOp() != nullptr && e->addOp()->getText() == "+";
        return transformBinary(e->expr(0), e->expr(1), plus ? BinaryOp::Add : BinaryOp::Sub, where);
    }
    if (auto* e = dynamic_cast<P::MulExprContext*>(ctx)) {
        const std::string op = e->mulOp() != nullptr ? e->mulOp()->getText() : "*";
        return transformBinary(e->expr(0), e->expr(1),
                               op == "*"   ? BinaryOp::Mul
                               : op == "/" ? BinaryOp::Div
                                           : BinaryOp::Mod,
                               where);
    }
    if (auto* e = dynamic_cast<P::CompareExprContext*>(ctx)) {
        return transformCompare(*e);
    }
    if (auto* e = dynamic_cast<P::NotExprContext*>(ctx)) {
        std::vector<ExprPtr> parts;
        parts.push_back(transformExpr(e->expr()));
        ExprPtr out = make(ExprKind::Unary, where, std::move(parts));
        out->unary_op = UnaryOp::Not;
        return out;
    }
    if (auto* e = dynamic_cast<P::NegateExprContext*>(ctx)) {
        return transformNegate(*e);
    }
    if (auto* e = dynamic_cast<P::InSetExprContext*>(ctx)) {
        return transformInSet(*e);
    }
    if (auto* e = dynamic_cast<P::InRangeExprContext*>(ctx)) {
        return transformInRange(*e);
    }
    if (auto* e = dynamic_cast<P::IfExprContext*>(ctx)) {
        return transformIf(*e);
    }
    return transformAtom(*ctx);
}

ExprPtr Transformer::transformBinary(P::ExprContext* left, P::ExprContext* right, BinaryOp op,
                                     SourceRange where) {
    std::vector<ExprPtr> parts;
    parts.push_back(transformExpr(left));
    parts.push_back(transformExpr(right));
    ExprPtr e = make(ExprKind::Binary, where, std::move(parts));
    e->binary_op = op;
    return e;
}

ExprPtr Transformer::transformCompare(P::CompareExprContext& ctx) {
    std::vector<ExprPtr> parts;
    parts.push_back(transformExpr(ctx.expr(0)));
    parts.push_back(transformExpr(ctx.expr(1)));
    ExprPtr e = make(ExprKind::Compare, range(&ctx), std::move(parts));
    const std::string op = ctx.compareOp() != nullptr ? ctx.compareOp()->getText() : "==";
    e->compare_op = op == "=="   ? CompareOp::Eq
                    : op == "!=" ? CompareOp::Ne
                    : op == "<"  ? CompareOp::Lt
                    : op == "<=" ? CompareOp::Le
                    : op == ">"  ? CompareOp::Gt
                                 : CompareOp::Ge;
    return e;
}

ExprPtr Transformer::transformInSet(P::InSetExprContext& ctx) {
    std::vector<ExprPtr> parts;
    for (P::ExprContext* operand : ctx.expr()) { // the value first, then the set's elements
        parts.push_back(transformExpr(operand));
    }
    if (parts.empty()) {
        return error_expr(range(&ctx));
    }
    return make(ExprKind::InSet, range(&ctx), std::move(parts));
}

ExprPtr Transformer::transformInRange(P::InRangeExprContext& ctx) {
    std::vector<ExprPtr> parts;
    for (std::size_t i = 0; i < 3; ++i) {
        parts.push_back(transformExpr(ctx.expr(i)));
    }
    return make(ExprKind::InRange, range(&ctx), std::move(parts));
}

ExprPtr Transformer::transformIf(P::IfExprContext& ctx) {
    std::vector<ExprPtr> parts;
    for (std::size_t i = 0; i < 3; ++i) {
        parts.push_back(transformExpr(ctx.expr(i)));
    }
    return make(ExprKind::If, range(&ctx), std::move(parts));
}

// `-5` is the literal -5 (so that -2147483648 fits); `-x` negates.
ExprPtr Transformer::transformNegate(P::NegateExprContext& ctx) {
    if (auto* literal = dynamic_cast<P::IntLiteralContext*>(ctx.expr())) {
        ExprPtr e = error_expr(range(&ctx));
        e->int_value = transformInt(literal->INT(), true);
        return e;
    }
    std::vector<ExprPtr> parts;
    parts.push_back(transformExpr(ctx.expr()));
    ExprPtr e = make(ExprKind::Unary, range(&ctx), std::move(parts));
    e->unary_op = UnaryOp::Neg;
    return e;
}

ExprPtr Transformer::transformAtom(P::ExprContext& ctx) {
    const SourceRange where = range(&ctx);
    if (auto* i = dynamic_cast<P::IntLiteralContext*>(&ctx)) {
        ExprPtr e = error_expr(where);
        e->int_value = transformInt(i->INT(), false);
        return e;
    }
    if (dynamic_cast<P::TrueLiteralContext*>(&ctx) != nullptr ||
        dynamic_cast<P::FalseLiteralContext*>(&ctx) != nullptr) {
        ExprPtr e = error_expr(where);
        e->kind = ExprKind::Bool;
        e->bool_value = dynamic_cast<P::TrueLiteralContext*>(&ctx) != nullptr;
        return e;
    }
    if (auto* s = dynamic_cast<P::SelfFeatureContext*>(&ctx)) {
        ExprPtr e = error_expr(where);
        e->kind = ExprKind::SelfFeature;
        e->name = ident(s->name());
        return e;
    }
    if (auto* o = dynamic_cast<P::OtherFeatureContext*>(&ctx)) {
        ExprPtr e = error_expr(where);
        e->kind = ExprKind::OtherFeature;
        e->name = ident(o->name());
        return e;
    }
    if (auto* c = dynamic_cast<P::CallContext*>(&ctx)) {
        ExprPtr e = make(ExprKind::Call, where, transformCallArgs(c->callArgs()));
        e->name = ident(c->name());
        return e;
    }
    if (auto* n = dynamic_cast<P::NameExprContext*>(&ctx)) {
        ExprPtr e = error_expr(where);
        e->kind = ExprKind::Name;
        e->name = ident(n->name());
        return e;
    }
    if (auto* p = dynamic_cast<P::ParensContext*>(&ctx)) {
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
