#include "evaluate.h"

#include "culture/model/arith.h"
#include "culture/sema/evaluate.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <unordered_map>

namespace culture::sema {

namespace {

using ir::ExprId;
using ir::Op;

// Values beyond this magnitude are treated as "anything": no overflow reasoning is needed.
constexpr std::int64_t kBig = std::int64_t{1} << 40;

struct Interval {
    std::int64_t lo = 0, hi = 0;
};

constexpr Interval kTop{std::numeric_limits<std::int64_t>::min(),
                        std::numeric_limits<std::int64_t>::max()};
constexpr Interval kBool{0, 1};

Interval clamp(std::int64_t lo, std::int64_t hi) {
    if (lo < -kBig || hi > kBig) {
        return kTop;
    }
    return {lo, hi};
}

bool is_top(Interval i) {
    return i.lo < -kBig || i.hi > kBig;
}

constexpr std::int64_t kInt32Span = std::int64_t{1} << 31;

std::int64_t magnitude(Interval i) {
    return std::max(i.lo < 0 ? -i.lo : i.lo, i.hi < 0 ? -i.hi : i.hi);
}

class IntervalEvaluator {
  public:
    explicit IntervalEvaluator(const ir::Culture& c) : c_(c) {}

    Interval eval(ExprId id) {
        if (auto it = memo_.find(id); it != memo_.end()) {
            return it->second;
        }
        const Interval r = compute(id);
        memo_.emplace(id, r);
        return r;
    }

  private:
    Interval compute(ExprId id) {
        const ir::Expr& e = c_.exprs[id];
        auto operand = [&](int i) { return eval(e.operands[static_cast<std::size_t>(i)]); };
        switch (e.op) {
        case Op::Const:
            return {e.value, e.value};
        case Op::LoadSelf:
        case Op::LoadOther:
            return {c_.features[e.feature].min, c_.features[e.feature].max};
        default:
            break;
        }
        const Interval a = operand(0);
        if (e.op == Op::Neg || e.op == Op::Not || e.op == Op::Abs) {
            if (is_top(a)) {
                return e.op == Op::Not ? kBool : kTop;
            }
            if (e.op == Op::Neg) {
                return {-a.hi, -a.lo};
            }
            if (e.op == Op::Abs) {
                if (a.lo >= 0) {
                    return a;
                }
                if (a.hi <= 0) {
                    return {-a.hi, -a.lo};
                }
                return {0, std::max(-a.lo, a.hi)};
            }
            if (a.lo == 0 && a.hi == 0) {
                return {1, 1};
            }
            if (a.lo > 0 || a.hi < 0) {
                return {0, 0};
            }
            return kBool;
        }
        if (e.op == Op::Select) {
            const Interval b = operand(1), cnd = a, d = operand(2);
            if (!is_top(cnd) && (cnd.lo > 0 || cnd.hi < 0)) {
                return b;
            }
            if (!is_top(cnd) && cnd.lo == 0 && cnd.hi == 0) {
                return d;
            }
            if (is_top(b) || is_top(d)) {
                return kTop;
            }
            return {std::min(b.lo, d.lo), std::max(b.hi, d.hi)};
        }
        const Interval b = operand(1);
        const bool top = is_top(a) || is_top(b);
        switch (e.op) {
        case Op::Add:
            return top ? kTop : clamp(a.lo + b.lo, a.hi + b.hi);
        case Op::Sub:
            return top ? kTop : clamp(a.lo - b.hi, a.hi - b.lo);
        case Op::Mul: {
            // Past 2^31 a product could overflow 64 bits: give up rather than reason about it.
            if (top || magnitude(a) > kInt32Span || magnitude(b) > kInt32Span) {
                return kTop;
            }
            const std::int64_t p[] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
            return clamp(*std::min_element(p, p + 4), *std::max_element(p, p + 4));
        }
        case Op::Div:
        case Op::Mod:
            return kTop; // division by zero is unknown; not worth modelling
        case Op::Min:
            return top ? kTop : Interval{std::min(a.lo, b.lo), std::min(a.hi, b.hi)};
        case Op::Max:
            return top ? kTop : Interval{std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
        case Op::Eq:
            if (top) {
                return kBool;
            }
            if (a.lo == a.hi && b.lo == b.hi && a.lo == b.lo) {
                return {1, 1};
            }
            return a.hi < b.lo || b.hi < a.lo ? Interval{0, 0} : kBool;
        case Op::Ne:
            if (top) {
                return kBool;
            }
            if (a.lo == a.hi && b.lo == b.hi && a.lo == b.lo) {
                return {0, 0};
            }
            return a.hi < b.lo || b.hi < a.lo ? Interval{1, 1} : kBool;
        case Op::Lt:
            return top            ? kBool
                   : a.hi < b.lo  ? Interval{1, 1}
                   : a.lo >= b.hi ? Interval{0, 0}
                                  : kBool;
        case Op::Le:
            return top            ? kBool
                   : a.hi <= b.lo ? Interval{1, 1}
                   : a.lo > b.hi  ? Interval{0, 0}
                                  : kBool;
        case Op::Gt:
            return top            ? kBool
                   : a.lo > b.hi  ? Interval{1, 1}
                   : a.hi <= b.lo ? Interval{0, 0}
                                  : kBool;
        case Op::Ge:
            return top            ? kBool
                   : a.lo >= b.hi ? Interval{1, 1}
                   : a.hi < b.lo  ? Interval{0, 0}
                                  : kBool;
        case Op::And: {
            const bool a_false = !is_top(a) && a.lo == 0 && a.hi == 0;
            const bool b_false = !is_top(b) && b.lo == 0 && b.hi == 0;
            return a_false || b_false ? Interval{0, 0} : kBool;
        }
        case Op::Or: {
            const bool a_false = !is_top(a) && a.lo == 0 && a.hi == 0;
            const bool b_false = !is_top(b) && b.lo == 0 && b.hi == 0;
            return a_false && b_false ? Interval{0, 0} : kBool;
        }
        default:
            return kTop;
        }
    }

    const ir::Culture& c_;
    std::unordered_map<ExprId, Interval> memo_;
};

// The verifier semantics over the IR tree (culture/sema/evaluate.h). Every operand is
// evaluated, as the straight-line bytecode does; an unknown operand of AND, OR or SELECT may
// still give a known result.
class Evaluator {
  public:
    Evaluator(const ir::Culture& c, std::span<const std::int32_t> self,
              std::span<const std::int32_t> other, std::span<const std::uint8_t> other_known)
        : c_(c), self_(self), other_(other), known_(other_known) {}

    std::optional<std::int64_t> eval(ExprId id) const {
        namespace arith = model::arith;
        using V = std::optional<std::int64_t>;
        const ir::Expr& e = c_.exprs[id];
        auto operand = [&](int i) { return eval(e.operands[static_cast<std::size_t>(i)]); };
        switch (e.op) {
        case Op::Const:
            return e.value;
        case Op::LoadSelf:
            return self_[e.feature];
        case Op::LoadOther:
            return known_.empty() || known_[e.feature] != 0 ? V(other_[e.feature]) : V();
        default:
            break;
        }
        const V a = operand(0);
        auto is_true = [](const V& v) { return v && *v != 0; };
        auto is_false = [](const V& v) { return v && *v == 0; };
        switch (e.op) {
        case Op::Neg:
            return a ? V(arith::neg(*a)) : V();
        case Op::Abs:
            return a ? V(arith::abs(*a)) : V();
        case Op::Not:
            return a ? V(*a == 0 ? 1 : 0) : V();
        case Op::Select: {
            const V then = operand(1), otherwise = operand(2);
            if (is_true(a)) {
                return then;
            }
            if (is_false(a)) {
                return otherwise;
            }
            return then && otherwise && *then == *otherwise ? then : V();
        }
        default:
            break;
        }
        const V b = operand(1);
        if (e.op == Op::And) {
            return is_false(a) || is_false(b) ? V(0) : a && b ? V(1) : V();
        }
        if (e.op == Op::Or) {
            return is_true(a) || is_true(b) ? V(1) : a && b ? V(0) : V();
        }
        if (!a || !b) {
            return V();
        }
        const std::int64_t x = *a, y = *b;
        switch (e.op) {
        case Op::Add:
            return arith::add(x, y);
        case Op::Sub:
            return arith::sub(x, y);
        case Op::Mul:
            return arith::mul(x, y);
        case Op::Div:
            return y == 0 ? V() : V(arith::div(x, y));
        case Op::Mod:
            return y == 0 ? V() : V(arith::mod(x, y));
        case Op::Min:
            return std::min(x, y);
        case Op::Max:
            return std::max(x, y);
        case Op::Eq:
            return x == y ? 1 : 0;
        case Op::Ne:
            return x != y ? 1 : 0;
        case Op::Lt:
            return x < y ? 1 : 0;
        case Op::Le:
            return x <= y ? 1 : 0;
        case Op::Gt:
            return x > y ? 1 : 0;
        case Op::Ge:
            return x >= y ? 1 : 0;
        default:
            return V();
        }
    }

  private:
    const ir::Culture& c_;
    std::span<const std::int32_t> self_, other_;
    std::span<const std::uint8_t> known_;
};

constexpr std::uint64_t kMaxCombinations = 4096;
constexpr std::size_t kMaxTreeForEnumeration = 512;

// The loads an expression makes (self/other features) and its size as a tree, capped.
void collect(const ir::Culture& c, ExprId id, std::vector<std::pair<bool, ir::FeatureId>>& loads,
             std::size_t& size) {
    if (++size > kMaxTreeForEnumeration) {
        return;
    }
    const ir::Expr& e = c.exprs[id];
    if (e.op == Op::LoadSelf || e.op == Op::LoadOther) {
        const std::pair<bool, ir::FeatureId> load{e.op == Op::LoadOther, e.feature};
        if (std::find(loads.begin(), loads.end(), load) == loads.end()) {
            loads.push_back(load);
        }
    }
    for (int i = 0; i < ir::arity(e.op); ++i) {
        collect(c, e.operands[static_cast<std::size_t>(i)], loads, size);
    }
}

} // namespace

std::optional<std::int64_t> evaluate(const ir::Culture& culture, ExprId expr,
                                     std::span<const std::int32_t> self,
                                     std::span<const std::int32_t> other,
                                     std::span<const std::uint8_t> other_known) {
    return Evaluator(culture, self, other, other_known).eval(expr);
}

bool never_holds(const ir::Culture& culture, ExprId expr) {
    if (expr == ir::kNoExpr) {
        return false; // "always true"
    }
    const Interval r = IntervalEvaluator(culture).eval(expr);
    if (!is_top(r) && r.lo == 0 && r.hi == 0) {
        return true;
    }
    std::vector<std::pair<bool, ir::FeatureId>> loads;
    std::size_t size = 0;
    collect(culture, expr, loads, size);
    if (size > kMaxTreeForEnumeration) {
        return false;
    }
    std::uint64_t combinations = 1;
    for (const auto& [other, f] : loads) {
        const ir::Feature& feature = culture.features[f];
        // In 64 bits: the domain of an int32 feature can hold 2^32 values.
        combinations *= static_cast<std::uint64_t>(std::int64_t{feature.max} - feature.min) + 1;
        if (combinations > kMaxCombinations) {
            return false;
        }
    }
    std::vector<std::int32_t> self(culture.features.size()), other(culture.features.size());
    for (const auto& [is_other, f] : loads) {
        (is_other ? other : self)[f] = culture.features[f].min;
    }
    for (std::uint64_t n = 0; n < combinations; ++n) {
        const auto result = Evaluator(culture, self, other, {}).eval(expr);
        if (!result || *result != 0) {
            return false;
        }
        // Next combination (odometer over the loads).
        for (const auto& [is_other, f] : loads) {
            std::int32_t& v = (is_other ? other : self)[f];
            if (v < culture.features[f].max) {
                ++v;
                break;
            }
            v = culture.features[f].min;
        }
    }
    return true;
}

} // namespace culture::sema
