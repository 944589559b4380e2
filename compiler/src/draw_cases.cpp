#include "draw_cases.h"

#include "culture/agents/population.h"
#include "culture/base/rng.h"

#include <numeric>
#include <optional>

namespace culture::compiler {

namespace {

struct Support {
    std::vector<model::Value> values;
    std::vector<double> probability;
};

// The values a feature's distribution can draw, with their probabilities; nullopt when there
// are more than kExactCombinations of them (then only sampling will do).
std::optional<Support> support_of(const model::Culture& culture, model::FeatureId f) {
    const model::Distribution d = agents::feature_distribution(culture, f);
    Support s;
    switch (d.kind) {
    case model::Distribution::Kind::Fixed:
        s.values.push_back(d.low);
        s.probability.push_back(1.0);
        break;
    case model::Distribution::Kind::Uniform: {
        const std::int64_t n = std::int64_t{d.high} - d.low + 1;
        if (n <= 0 || static_cast<std::uint64_t>(n) > kExactCombinations) {
            return std::nullopt;
        }
        for (std::int64_t v = d.low; v <= d.high; ++v) {
            s.values.push_back(static_cast<model::Value>(v));
            s.probability.push_back(1.0 / static_cast<double>(n));
        }
        break;
    }
    case model::Distribution::Kind::Weighted: {
        const double total = std::accumulate(d.weights.begin(), d.weights.end(), 0.0);
        for (std::size_t i = 0; i < d.weights.size(); ++i) {
            if (d.weights[i] > 0.0 && total > 0.0) {
                s.values.push_back(culture.features[f].min + static_cast<model::Value>(i));
                s.probability.push_back(d.weights[i] / total);
            }
        }
        break;
    }
    }
    return s;
}

} // namespace

void mark_reads(const ir::Culture& c, ir::ExprId root, std::vector<bool>& self_reads,
                std::vector<bool>& other_reads) {
    std::vector<ir::ExprId> work{root};
    while (!work.empty()) {
        const ir::ExprId id = work.back();
        work.pop_back();
        if (id == ir::kNoExpr) {
            continue;
        }
        const ir::Expr& e = c.exprs[id];
        if (e.op == ir::Op::LoadSelf) {
            self_reads[e.feature] = true;
        } else if (e.op == ir::Op::LoadOther) {
            other_reads[e.feature] = true;
        }
        for (int i = 0; i < ir::arity(e.op); ++i) {
            work.push_back(e.operands[static_cast<std::size_t>(i)]);
        }
    }
}

DrawCases::DrawCases(const model::Culture& culture, const std::vector<bool>& reads)
    : culture_(culture) {
    const std::size_t nf = culture.features.size();
    base_.assign(nf, 0);
    for (model::FeatureId f = 0; f < nf; ++f) {
        base_[f] = agents::feature_distribution(culture, f).low; // a value it can draw
    }
    for (model::FeatureId f = 0; f < reads.size() && f < nf; ++f) {
        if (!reads[f]) {
            continue;
        }
        Slot& slot = slots_.emplace_back();
        slot.feature = f;
        if (!exact_) {
            continue;
        }
        std::optional<Support> s = support_of(culture, f);
        if (!s) {
            exact_ = false;
            continue;
        }
        combinations_ *= std::max<std::uint64_t>(s->values.size(), 1);
        exact_ = combinations_ <= kExactCombinations;
        slot.values = std::move(s->values);
        slot.probability = std::move(s->probability);
    }
}

void DrawCases::visit(const Visit& visit) const {
    std::vector<model::Value> values = base_;
    if (!exact_) {
        base::Rng rng(1); // a fixed seed: the same culture always gets the same estimate
        std::vector<model::Distribution> distributions;
        for (const Slot& slot : slots_) {
            distributions.push_back(agents::feature_distribution(culture_, slot.feature));
        }
        for (int n = 0; n < kSampledDraws; ++n) {
            for (std::size_t i = 0; i < slots_.size(); ++i) {
                values[slots_[i].feature] =
                    agents::draw_value(culture_.features[slots_[i].feature], distributions[i], rng);
            }
            visit(values, 1.0 / kSampledDraws);
        }
        return;
    }
    for (const Slot& slot : slots_) {
        if (slot.values.empty()) {
            return; // a weighted feature with no weight: nothing can be drawn
        }
    }
    // Every combination, odometer-wise, with its probability.
    std::vector<std::size_t> at(slots_.size(), 0);
    for (std::uint64_t n = 0; n < combinations_; ++n) {
        double weight = 1.0;
        for (std::size_t i = 0; i < slots_.size(); ++i) {
            values[slots_[i].feature] = slots_[i].values[at[i]];
            weight *= slots_[i].probability[at[i]];
        }
        visit(values, weight);
        for (std::size_t i = 0; i < slots_.size(); ++i) {
            if (++at[i] < slots_[i].values.size()) {
                break;
            }
            at[i] = 0;
        }
    }
}

} // namespace culture::compiler
